#include "server/metrics.hpp"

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

void Metrics::observe(const std::string& route, const std::string& method, int status, double seconds) {
  const std::string labels = "route=\"" + escape(route) + "\",method=\"" + method + "\",status=\"" +
                             std::to_string(status) + "\"";
  std::lock_guard lock(mutex_);
  ++requests_[labels];
  Histogram& h = latency_[route];
  for (std::size_t i = 0; i < kBuckets.size(); ++i)
    if (seconds <= kBuckets[i]) ++h.buckets[i];
  ++h.count;
  h.sum += seconds;
}

std::string Metrics::render(const std::string& extra) const {
  std::lock_guard lock(mutex_);
  std::string out;
  out += "# HELP mimic_http_requests_total HTTP requests by route, method and status.\n";
  out += "# TYPE mimic_http_requests_total counter\n";
  for (const auto& [labels, n] : requests_) out += "mimic_http_requests_total{" + labels + "} " + std::to_string(n) + "\n";
  out += "# HELP mimic_http_request_duration_seconds Time from request read to response ready, by route.\n";
  out += "# TYPE mimic_http_request_duration_seconds histogram\n";
  for (const auto& [route, h] : latency_) {
    const std::string r = "route=\"" + escape(route) + "\"";
    for (std::size_t i = 0; i < kBuckets.size(); ++i)
      out += "mimic_http_request_duration_seconds_bucket{" + r + ",le=\"" + number(kBuckets[i]) + "\"} " +
             std::to_string(h.buckets[i]) + "\n";
    out += "mimic_http_request_duration_seconds_bucket{" + r + ",le=\"+Inf\"} " + std::to_string(h.count) + "\n";
    out += "mimic_http_request_duration_seconds_sum{" + r + "} " + number(h.sum) + "\n";
    out += "mimic_http_request_duration_seconds_count{" + r + "} " + std::to_string(h.count) + "\n";
  }
  return out + extra;
}

}  // namespace mimic::server
