#include "server/transport/http_server.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "server/app/upload_sink.hpp"
#include "server/http/query.hpp"
#include "server/http/request_policy.hpp"

namespace mimic::server {
namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

// The remote address, an IPv4 client seen through an IPv6 socket as itself.
std::string address_of(const tcp::socket& socket) {
  beast::error_code ec;
  auto address = socket.remote_endpoint(ec).address();
  if (ec) return "unknown";
  if (address.is_v6() && address.to_v6().is_v4_mapped()) address = net::ip::make_address_v4(net::ip::v4_mapped, address.to_v6());
  return address.to_string();
}

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, App& app) : stream_(std::move(socket)), app_(app), client_(address_of(stream_.socket())) {
    ++app_.connections();
  }
  ~Session() {
    if (upload_slot_) app_.end_upload();
    if (admitted_) app_.leave_client(client_);
    if (counted_) --app_.connections();
  }

  void start() {
    const bool over_cap = app_.connections() > app_.config().max_connections;
    // One address may hold only its share of the cap: idle sockets from one client cannot lock the others out.
    admitted_ = !over_cap && app_.admit_client(client_);
    if (!admitted_) {
      // Over the cap (idle or slow clients holding the others): say so and close, at once and
      // uncounted (no lingering read: a flood of refused connections must not hold the cap).
      keep_alive_ = false;
      refused_ = true;
      counted_ = false;
      --app_.connections();
      auto self = shared_from_this();
      const std::string why = over_cap ? "the server has " + std::to_string(app_.config().max_connections) + " connections open"
                                       : "this address has " + std::to_string(app_.client_share()) +
                                             " connections open, its share of the " +
                                             std::to_string(app_.config().max_connections) + " the server takes";
      return net::dispatch(stream_.get_executor(), [self, why] {
        self->reply(error_response(http::status::service_unavailable, "too_many_connections", why + "; try again shortly"), true);
      });
    }
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read_header, shared_from_this()));
  }

 private:
  std::chrono::seconds timeout() const { return std::chrono::seconds(app_.config().request_timeout_s); }

  Response upload_too_large() const { return UploadSink::too_large(app_); }

  void read_header() {
    header_.emplace();
    header_->header_limit(16 * 1024);
    // The limit depends on the route and is set once it is known. (Not boost::none: Beast 1.74
    // compares the Content-Length against the optional, and any length exceeds "none".)
    header_->body_limit(std::numeric_limits<std::uint64_t>::max());
    req_ = Request{};
    method_known_ = false;
    stream_.expires_after(timeout());
    http::async_read_header(stream_, buffer_, *header_,
                            beast::bind_front_handler(&Session::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
        ec == net::error::connection_reset || ec == net::error::eof)
      return close();
    if (ec == http::error::header_limit)
      return reply(error_response(http::status::request_header_fields_too_large, "header_too_large",
                                  "the request header is larger than 16 KiB"), true);
    if (ec)
      return reply(error_response(http::status::bad_request, "bad_request", "malformed HTTP request: " + ec.message()), true);
    const auto& h = header_->get();
    keep_alive_ = h.keep_alive();
    req_.method = h.method();
    method_known_ = true;
    req_.headers = h.base();
    // A body whose length cannot be known is never read: the connection closes (no smuggling).
    if (auto unframed = check_framing(h)) return reply(*unframed, true);
    try {
      parse_target(std::string_view(h.target().data(), h.target().size()), req_);
    } catch (const ApiError& e) {
      return reply(error_response(e.status(), e.code(), e.what(), e.field()), true);
    }
    // A write from another site's page, or to a name rebound to this machine: refused before its body.
    if (auto foreign = check_origin(req_, app_.origin_policy())) return reply(*foreign, true);
    if (app_.is_upload(req_)) {
      if (auto denied = app_.check_auth(req_)) return reply(*denied, true);  // before reading a byte of body
      const auto length = header_->content_length();  // none when chunked
      if (length && *length > app_.config().upload_limit) return reply(upload_too_large(), true);
      if (!length && !header_->chunked())
        return reply(error_response(http::status::length_required, "length_required",
                                    "an upload needs a body: a Content-Length, or Transfer-Encoding: chunked",
                                    "Content-Length"), true);
      // A chunked upload's size is known only at its end: the disk check here is for the space
      // kept free, the upload limit is held while it streams, and a disk that fills answers 507.
      if (auto refused = app_.admit_upload(req_, length.value_or(0))) return reply(*refused, true);
      upload_slot_ = true;
      sink_.emplace(app_, length.has_value());
      if (auto refused = sink_->open()) {
        drop_upload();
        return reply(*refused, true);
      }
      upload_.emplace(std::move(*header_));
      upload_->body_limit(app_.config().upload_limit);
      return continue_then(&Session::read_upload);
    }
    // Refused on its Content-Length, before the body is awaited.
    if (header_->content_length() && *header_->content_length() > app_.config().body_limit)
      return reply(error_response(http::status::payload_too_large, "too_large", "the request body is larger than " +
                                  std::to_string(app_.config().body_limit) + " bytes", "body"), true);
    text_.emplace(std::move(*header_));
    text_->body_limit(app_.config().body_limit);
    continue_then(&Session::read_text_body);
  }

  // Answers "Expect: 100-continue" (curl sends it for bodies over 1 KiB) before reading the body.
  void continue_then(void (Session::*next)()) {
    const auto expect = req_.headers[http::field::expect];
    if (!beast::iequals(expect, "100-continue")) return (this->*next)();
    auto res = std::make_shared<http::response<http::empty_body>>(http::status::continue_, 11);
    http::async_write(stream_, *res, [self = shared_from_this(), res, next](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      ((*self).*next)();
    });
  }

  void read_text_body() {
    if (text_->is_done()) return on_text_body({}, 0);
    stream_.expires_after(timeout());
    http::async_read(stream_, buffer_, *text_, beast::bind_front_handler(&Session::on_text_body, shared_from_this()));
  }

  void on_text_body(beast::error_code ec, std::size_t) {
    if (ec == http::error::body_limit)
      return reply(error_response(http::status::payload_too_large, "too_large", "the request body is larger than " +
                                  std::to_string(app_.config().body_limit) + " bytes", "body"), true);
    if (ec) return close();
    req_.body = std::move(text_->get().body());
    text_.reset();
    respond();
  }

  // The body goes straight from the socket to the file in pieces of up to 1 MiB, whether it
  // comes with a Content-Length or chunked (Beast's parser decodes the chunks into the buffer),
  // so memory stays flat whatever the size.
  void read_upload() {
    if (!upload_buffer_) upload_buffer_ = std::make_unique<char[]>(kUploadChunk);
    if (upload_->is_done()) return finish_upload();
    auto& body = upload_->get().body();
    body.data = upload_buffer_.get();
    body.size = kUploadChunk;
    stream_.expires_after(timeout());  // per piece: a large upload may take long, a stalled one may not
    http::async_read_some(stream_, buffer_, *upload_, beast::bind_front_handler(&Session::on_upload, shared_from_this()));
  }

  void on_upload(beast::error_code ec, std::size_t) {
    if (ec == http::error::need_buffer) ec = {};  // the piece is full
    if (ec == http::error::body_limit) {  // chunked, past the limit as it streamed
      drop_upload();
      return reply(upload_too_large(), true);
    }
    if (ec && ec.category() == http::make_error_code(http::error::bad_chunk).category() && ec != http::error::partial_message) {
      drop_upload();
      return reply(error_response(http::status::bad_request, "bad_request", "malformed upload body: " + ec.message(), "body"), true);
    }
    if (ec) return close();  // the client went away or stalled: the partial file is removed
    const std::size_t got = kUploadChunk - upload_->get().body().size;
    if (got > 0) {
      if (auto refused = sink_->append(upload_buffer_.get(), got)) {
        drop_upload();
        return reply(*refused, true);
      }
    }
    if (upload_->is_done()) return finish_upload();
    if (auto refused = sink_->too_slow()) {
      drop_upload();
      return reply(*refused, true);
    }
    read_upload();
  }

  void finish_upload() {
    sink_->hand_to(req_);
    respond();
    drop_upload();  // stored by the handler, or to be discarded
  }

  void drop_upload() {
    upload_.reset();
    if (upload_slot_) app_.end_upload();
    upload_slot_ = false;
    sink_.reset();  // the partial file goes with it
  }

  void respond() { reply(app_.handle(req_), false, true); }

  // `counted`: App::handle counted it already. Every other reply (refused before routing: the
  // connection cap, a bad header, an upload's size, rate or disk) is counted here, as route
  // "unrouted", so the metrics see every reply.
  void reply(Response r, bool close_after, bool counted = false) {
    if (!counted)
      app_.metrics().observe("unrouted", method_known_ ? std::string(http::to_string(req_.method)) : "unknown",
                             static_cast<int>(r.status), 0.0);
    auto res = std::make_shared<http::response<http::string_body>>(r.status, 11);
    res->set(http::field::server, "mimicd");
    if (!r.content_type.empty() && (!r.body.empty() || r.status != http::status::no_content))
      res->set(http::field::content_type, r.content_type);
    for (const auto& [k, v] : r.headers) res->set(k, v);
    const bool head = req_.method == http::verb::head;
    const std::size_t length = r.body.size();
    if (!head) res->body() = std::move(r.body);
    const bool close = close_after || !keep_alive_ || app_.draining();
    res->keep_alive(!close);
    res->prepare_payload();
    if (r.status == http::status::not_modified)
      res->erase(http::field::content_length);  // it would have to be the 200's (RFC 9110 8.6)
    else if (head && r.status != http::status::no_content)
      res->content_length(length);  // the GET's length, no body (RFC 9110 9.3.2)
    stream_.expires_after(timeout());
    http::async_write(stream_, *res, [self = shared_from_this(), res, close](beast::error_code ec, std::size_t) {
      if (ec || close) return self->close();
      self->read_header();
    });
  }

  void close() {
    drop_upload();
    beast::error_code ec;
    if (refused_) {
      stream_.socket().close(ec);
      return;
    }
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    drain(0);
  }

  // A lingering close: after the reply, whatever the client is still sending (the body of a
  // refused upload) is read and dropped for a moment, so its side sees the reply instead of a
  // reset connection. Bounded: 2 s and 8 MiB at most.
  void drain(std::size_t drained) {
    if (drained > (8u << 20)) return;
    if (!drain_buffer_) drain_buffer_ = std::make_unique<char[]>(kDrainChunk);
    stream_.expires_after(std::chrono::seconds(2));
    stream_.async_read_some(net::buffer(drain_buffer_.get(), kDrainChunk),
                            [self = shared_from_this(), drained](beast::error_code ec, std::size_t n) {
                              if (!ec) self->drain(drained + n);
                            });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  App& app_;
  std::optional<http::request_parser<http::empty_body>> header_;
  std::optional<http::request_parser<http::string_body>> text_;
  static constexpr std::size_t kUploadChunk = 1 << 20;
  static constexpr std::size_t kDrainChunk = 64 << 10;
  std::unique_ptr<char[]> drain_buffer_;
  std::unique_ptr<char[]> upload_buffer_;
  std::optional<http::request_parser<http::buffer_body>> upload_;
  bool upload_slot_ = false;
  std::optional<UploadSink> sink_;
  Request req_;
  bool keep_alive_ = true;
  bool method_known_ = false;  // the request line has been read
  std::string client_;         // the remote address
  bool admitted_ = false;      // counted in the client's share
  bool refused_ = false;       // over the connection cap: one reply, then closed
  bool counted_ = true;        // in App::connections()
};

}  // namespace

HttpServer::HttpServer(App& app) : app_(app), acceptor_(net::make_strand(ioc_)) {}

HttpServer::~HttpServer() { stop(); }

std::uint16_t HttpServer::listen(const std::string& address, std::uint16_t port) {
  const tcp::endpoint endpoint(net::ip::make_address(address), port);
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
  accept();
  return acceptor_.local_endpoint().port();
}

void HttpServer::accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec == net::error::operation_aborted) return;
      std::fprintf(stderr, "mimicd: accept: %s\n", ec.message().c_str());
    } else {
      // Replies are written whole: Nagle's algorithm would only hold back their last segment.
      beast::error_code opt;
      socket.set_option(tcp::no_delay(true), opt);
      std::make_shared<Session>(std::move(socket), app_)->start();
    }
    if (acceptor_.is_open()) accept();
  });
}

void HttpServer::run(int threads) {
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back([this] { ioc_.run(); });
  ioc_.run();
  for (auto& t : pool) t.join();
}

void HttpServer::stop() {
  net::post(acceptor_.get_executor(), [this] {
    beast::error_code ec;
    acceptor_.close(ec);
  });
  ioc_.stop();
}

}  // namespace mimic::server
