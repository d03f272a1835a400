#pragma once
// The HTTP/1.1 transport (Boost.Beast, after its async server examples): an acceptor, one session
// per connection with keep-alive, on a pool of threads. Request headers are read first; an upload
// (POST /v1/demos) then streams its body into a file in the data folder chunk by chunk (never held
// in memory, size-limited, each chunk within the timeout), everything else is read into memory
// under a smaller limit. The App does the rest.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "server/app/app.hpp"

namespace mimic::server {

class HttpServer {
 public:
  explicit HttpServer(App& app);
  ~HttpServer();
  // Binds and starts accepting; returns the bound port (useful with port 0).
  std::uint16_t listen(const std::string& address, std::uint16_t port);
  // Runs the I/O threads until stop(); blocks.
  void run(int threads);
  // Stops accepting; in-flight requests finish; run() returns.
  void stop();
  boost::asio::io_context& io() { return ioc_; }

 private:
  void accept();
  App& app_;
  boost::asio::io_context ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
};

}  // namespace mimic::server
