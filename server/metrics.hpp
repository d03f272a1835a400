#pragma once
// Prometheus metrics: request counts by route, method and status, and latency histograms by
// route. Jobs by state and the database size are read from the store at scrape time.
#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>

namespace mimic::server {

class Metrics {
 public:
  static constexpr std::array<double, 12> kBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
                                                      0.05,   0.1,   0.25,   0.5,   1.0,  2.5};
  void observe(const std::string& route, const std::string& method, int status, double seconds);
  // The text exposition format; `extra` is appended (gauges computed by the caller).
  std::string render(const std::string& extra) const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kBuckets.size()> buckets{};
    std::uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::uint64_t> requests_;  // label set -> count
  std::map<std::string, Histogram> latency_;       // route -> histogram
};

}  // namespace mimic::server
