// process_* metrics as Prometheus's client libraries name them, from /proc (Linux).
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server/metrics/metrics.hpp"

namespace mimic::server {
namespace {

// The fields of /proc/self/stat after the command name (which may hold spaces): field 3 first.
std::vector<std::string> stat_fields() {
  std::ifstream in("/proc/self/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream rest(line.substr(line.rfind(')') + 2));
  std::vector<std::string> fields;
  for (std::string f; rest >> f;) fields.push_back(f);
  return fields;
}

double boot_time() {
  std::ifstream in("/proc/stat");
  for (std::string key; in >> key;) {
    if (key == "btime") {
      double t = 0;
      in >> t;
      return t;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0;
}

std::string gauge(const std::string& name, const std::string& help, const std::string& type, double value) {
  std::ostringstream out;
  out.precision(15);
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " " << type << "\n" << name << " " << value << "\n";
  return out.str();
}

}  // namespace

std::string process_metrics() {
  const std::vector<std::string> f = stat_fields();  // f[k] is field k + 3 of proc(5)
  if (f.size() < 22) return "";
  const double ticks = static_cast<double>(::sysconf(_SC_CLK_TCK));
  const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  const double cpu = (std::stod(f[11]) + std::stod(f[12])) / ticks;  // utime + stime
  const double start = boot_time() + std::stod(f[19]) / ticks;
  std::size_t fds = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    ++fds;
  rlimit limit{};
  ::getrlimit(RLIMIT_NOFILE, &limit);
  return gauge("process_cpu_seconds_total", "User and system CPU time spent, in seconds.", "counter", cpu) +
         gauge("process_resident_memory_bytes", "Resident memory size in bytes.", "gauge", std::stod(f[21]) * page) +
         gauge("process_virtual_memory_bytes", "Virtual memory size in bytes.", "gauge", std::stod(f[20])) +
         gauge("process_start_time_seconds", "Start time of the process since the Unix epoch, in seconds.", "gauge", start) +
         gauge("process_open_fds", "Open file descriptors.", "gauge", static_cast<double>(fds)) +
         gauge("process_max_fds", "The limit of open file descriptors.", "gauge", static_cast<double>(limit.rlim_cur));
}

}  // namespace mimic::server
