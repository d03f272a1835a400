#pragma once
// Prometheus metrics: request counts by route, method and status, and latency histograms by
// route; jobs finished by kind and outcome, with their durations; the process's own figures.
// Jobs by state and the database size are read from the store at scrape time.
#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>

namespace mimic::server {

using Buckets = std::array<double, 12>;

// One Prometheus histogram's counts (cumulative buckets are made when rendered).
struct Histogram {
  std::array<std::uint64_t, 12> buckets{};
  std::uint64_t count = 0;
  double sum = 0;
  void add(const Buckets& bounds, double value);
  // The _bucket, _sum and _count lines of metric `name` with `labels` ("route=\"x\"").
  std::string render(const std::string& name, const std::string& labels, const Buckets& bounds) const;
};

class Metrics {
 public:
  static constexpr Buckets kBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5};
  void observe(const std::string& route, const std::string& method, int status, double seconds);
  // The text exposition format; `extra` is appended (gauges computed by the caller).
  std::string render(const std::string& extra) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::uint64_t> requests_;  // label set -> count
  std::map<std::string, Histogram> latency_;       // route -> histogram
};

// Jobs as workers finish them: how many by kind and outcome (done, failed), and how long each
// kind ran (seconds to tens of minutes).
class JobMetrics {
 public:
  static constexpr Buckets kBuckets = {0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 120, 300, 900};
  void observe(const std::string& kind, const std::string& outcome, double seconds);
  std::string render() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::uint64_t> finished_;  // label set -> count
  std::map<std::string, Histogram> duration_;      // kind -> histogram
};

// The process's own figures by Prometheus's conventions (process_cpu_seconds_total,
// process_resident_memory_bytes, process_open_fds, ...), read from /proc at scrape time.
std::string process_metrics();

}  // namespace mimic::server
