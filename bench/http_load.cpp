// http_load: a loopback HTTP/1.1 load generator (keep-alive, N connections, fixed duration) that
// reports throughput and latency percentiles. It refuses any host but 127.0.0.1 / localhost.
// Usage: http_load --port P [--port P2 ...] [--connections 64] [--seconds 10] [--threads 1] [--rate R] TARGET_FILE
//   TARGET_FILE: one request target (path?query) per line, used round-robin.
//   Without --rate each connection sends its next request as soon as the last is answered (a
//   closed loop: the server saturates, latency is queueing). With --rate R the connections share
//   a fixed schedule of R requests/s (an open loop, as wrk2 does), and each latency counts from
//   the moment its request was due, so a stalled server is not excused (coordinated omission).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

// A response body that is counted, not kept: the generator must cost far less than the server.
struct CountingBody {
  using value_type = std::size_t;
  static std::uint64_t size(const value_type& v) { return v; }
  class reader {
   public:
    template <bool isRequest, class Fields>
    reader(http::header<isRequest, Fields>&, value_type& n) : n_(n) {}
    void init(const boost::optional<std::uint64_t>&, beast::error_code& ec) {
      n_ = 0;
      ec = {};
    }
    template <class ConstBufferSequence>
    std::size_t put(const ConstBufferSequence& buffers, beast::error_code& ec) {
      const std::size_t n = net::buffer_size(buffers);
      n_ += n;
      ec = {};
      return n;
    }
    void finish(beast::error_code& ec) { ec = {}; }

   private:
    value_type& n_;
  };
};

struct Stats {
  std::vector<double> latencies_ms;
  std::uint64_t errors = 0;
  std::uint64_t bytes = 0;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(net::io_context& ioc, tcp::endpoint ep, const std::vector<std::string>& targets, std::size_t offset,
             Clock::time_point stop_at, Stats& stats, Clock::duration interval = {}, Clock::time_point first_due = {})
      : stream_(ioc), timer_(ioc), ep_(ep), targets_(targets), next_(offset), stop_at_(stop_at), stats_(stats),
        interval_(interval), due_(first_due) {
    // Beast reads as much as the buffer has room for (at least 512 bytes): room for 64 KiB keeps
    // an 80 KB reply at two reads instead of a hundred and sixty.
    buffer_.reserve(1 << 16);
  }

  void start() {
    stream_.async_connect(ep_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) {
        ++self->stats_.errors;
        return;
      }
      self->send();
    });
  }

 private:
  // Paced: wait for the next due time (if it has not passed), and time from it.
  void send() {
    if (interval_ == Clock::duration{}) return send_now(Clock::now());
    const auto due = due_;
    due_ += interval_;
    if (due >= stop_at_) return;
    if (due <= Clock::now()) return send_now(due);
    timer_.expires_at(due);
    timer_.async_wait([self = shared_from_this(), due](beast::error_code ec) {
      if (!ec) self->send_now(due);
    });
  }

  void send_now(Clock::time_point timed_from) {
    if (Clock::now() >= stop_at_) return;
    req_ = {http::verb::get, targets_[next_++ % targets_.size()], 11};
    req_.set(http::field::host, "127.0.0.1");
    req_.keep_alive(true);
    sent_ = timed_from;
    http::async_write(stream_, req_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        ++self->stats_.errors;
        return;
      }
      self->res_ = {};
      http::async_read(self->stream_, self->buffer_, self->res_, [self](beast::error_code ec2, std::size_t n) {
        if (ec2) {
          ++self->stats_.errors;
          return;
        }
        self->stats_.latencies_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - self->sent_).count());
        self->stats_.bytes += n;
        if (self->res_.result() != http::status::ok) ++self->stats_.errors;
        self->send();
      });
    });
  }

  beast::tcp_stream stream_;
  net::steady_timer timer_;
  tcp::endpoint ep_;
  const std::vector<std::string>& targets_;
  std::size_t next_;
  Clock::time_point stop_at_;
  Stats& stats_;
  beast::flat_buffer buffer_;
  http::request<http::empty_body> req_;
  http::response<CountingBody> res_;
  Clock::time_point sent_;
  Clock::duration interval_;  // zero: closed loop
  Clock::time_point due_;
};

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"http_load: loopback HTTP load generator"};
  std::string host = "127.0.0.1", target_file;
  std::vector<unsigned short> ports;  // several: the connections spread over them round-robin
  int connections = 64, seconds = 10, threads = 1;
  double rate = 0;
  app.add_option("--host", host, "127.0.0.1 or localhost only");
  app.add_option("--port", ports, "One or more ports (instances behind no balancer)")->required();
  app.add_option("--connections", connections)->check(CLI::Range(1, 1024));
  app.add_option("--seconds", seconds)->check(CLI::Range(1, 600));
  app.add_option("--threads", threads)->check(CLI::Range(1, 16));
  app.add_option("--rate", rate, "Requests/s on a fixed schedule (0: as fast as answered)")->check(CLI::Range(0.0, 1e6));
  app.add_option("targets", target_file, "File with one request target per line")->required();
  CLI11_PARSE(app, argc, argv);
  if (host != "127.0.0.1" && host != "localhost") {
    std::fprintf(stderr, "http_load: only loopback targets are allowed\n");
    return 2;
  }
  std::vector<std::string> targets;
  std::ifstream in(target_file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) targets.push_back(line);
  if (targets.empty()) {
    std::fprintf(stderr, "http_load: no targets in %s\n", target_file.c_str());
    return 2;
  }
  net::io_context ioc;
  const auto loopback = net::ip::make_address("127.0.0.1");
  std::vector<Stats> stats(static_cast<std::size_t>(connections));
  const auto started = Clock::now();
  const auto stop_at = started + std::chrono::seconds(seconds);
  for (int i = 0; i < connections; ++i) {
    stats[static_cast<std::size_t>(i)].latencies_ms.reserve(200000);
    // Paced: each connection sends every connections/rate seconds, the connections spread evenly.
    const auto interval = rate > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(connections / rate))
                                   : Clock::duration{};
    const auto first_due = started + std::chrono::milliseconds(200) + interval * i / connections;
    const tcp::endpoint ep(loopback, ports[static_cast<std::size_t>(i) % ports.size()]);
    std::make_shared<Connection>(ioc, ep, targets, static_cast<std::size_t>(i) * 7919, stop_at,
                                 stats[static_cast<std::size_t>(i)], interval, first_due)->start();
  }
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back([&] { ioc.run(); });
  ioc.run();
  for (auto& t : pool) t.join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
  std::vector<double> all;
  std::uint64_t errors = 0, bytes = 0;
  for (auto& s : stats) {
    all.insert(all.end(), s.latencies_ms.begin(), s.latencies_ms.end());
    errors += s.errors;
    bytes += s.bytes;
  }
  const double n = static_cast<double>(all.size());
  if (rate > 0) std::printf("offered %.0f req/s on a fixed schedule; latency from each request's due time\n", rate);
  std::printf("requests %zu in %.1f s: %.0f req/s, %.1f MB/s, errors %llu\n", all.size(), elapsed, n / elapsed,
              static_cast<double>(bytes) / elapsed / 1e6, static_cast<unsigned long long>(errors));
  std::printf("latency ms: p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n", percentile(all, 0.5), percentile(all, 0.9),
              percentile(all, 0.99), all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()));
  return errors == 0 ? 0 : 1;
}
