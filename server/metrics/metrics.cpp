#include "server/metrics/metrics.hpp"

#include <cstdio>

namespace mimic::server {
namespace {

std::string escape(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

void Histogram::add(const Buckets& bounds, double value) {
  for (std::size_t i = 0; i < bounds.size(); ++i)
    if (value <= bounds[i]) ++buckets[i];
  ++count;
  sum += value;
}

std::string Histogram::render(const std::string& name, const std::string& labels, const Buckets& bounds) const {
  std::string out;
  for (std::size_t i = 0; i < bounds.size(); ++i)
    out += name + "_bucket{" + labels + ",le=\"" + number(bounds[i]) + "\"} " + std::to_string(buckets[i]) + "\n";
  out += name + "_bucket{" + labels + ",le=\"+Inf\"} " + std::to_string(count) + "\n";
  out += name + "_sum{" + labels + "} " + number(sum) + "\n";
  out += name + "_count{" + labels + "} " + std::to_string(count) + "\n";
  return out;
}

void Metrics::observe(const std::string& route, const std::string& method, int status, double seconds) {
  const std::string labels = "route=\"" + escape(route) + "\",method=\"" + method + "\",status=\"" +
                             std::to_string(status) + "\"";
  std::lock_guard lock(mutex_);
  ++requests_[labels];
  latency_[route].add(kBuckets, seconds);
}

std::string Metrics::render(const std::string& extra) const {
  std::lock_guard lock(mutex_);
  std::string out;
  out += "# HELP mimic_http_requests_total HTTP requests by route, method and status.\n";
  out += "# TYPE mimic_http_requests_total counter\n";
  for (const auto& [labels, n] : requests_) out += "mimic_http_requests_total{" + labels + "} " + std::to_string(n) + "\n";
  out += "# HELP mimic_http_request_duration_seconds Time from request read to response ready, by route.\n";
  out += "# TYPE mimic_http_request_duration_seconds histogram\n";
  for (const auto& [route, h] : latency_)
    out += h.render("mimic_http_request_duration_seconds", "route=\"" + escape(route) + "\"", kBuckets);
  return out + extra;
}

void JobMetrics::observe(const std::string& kind, const std::string& outcome, double seconds) {
  std::lock_guard lock(mutex_);
  ++finished_["kind=\"" + kind + "\",outcome=\"" + outcome + "\""];
  duration_[kind].add(kBuckets, seconds);
}

std::string JobMetrics::render() const {
  std::lock_guard lock(mutex_);
  std::string out = "# HELP mimic_jobs_finished_total Jobs finished by this process, by kind and outcome.\n"
                    "# TYPE mimic_jobs_finished_total counter\n";
  for (const auto& [labels, n] : finished_) out += "mimic_jobs_finished_total{" + labels + "} " + std::to_string(n) + "\n";
  out += "# HELP mimic_job_duration_seconds How long finished jobs ran, by kind.\n"
         "# TYPE mimic_job_duration_seconds histogram\n";
  for (const auto& [kind, h] : duration_) out += h.render("mimic_job_duration_seconds", "kind=\"" + kind + "\"", kBuckets);
  return out;
}

}  // namespace mimic::server
