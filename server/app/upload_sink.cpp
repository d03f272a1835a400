#include "server/app/upload_sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "server/app/app.hpp"

namespace mimic::server {

UploadSink::UploadSink(App& app, bool size_known) : app_(app), watch_space_(!size_known) {}

UploadSink::~UploadSink() { discard(); }

Response UploadSink::too_large(const App& app) {
  return error_response(http::status::payload_too_large, "too_large",
                        "the recording is larger than the upload limit of " + std::to_string(app.config().upload_limit) +
                            " bytes; nothing was stored",
                        "body");
}

std::optional<Response> UploadSink::open() {
  path_ = app_.data().new_upload_path();
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    path_.clear();
    return error_response(http::status::insufficient_storage, "cannot_store", std::string("cannot store the upload: ") + std::strerror(err));
  }
  return std::nullopt;
}

std::optional<Response> UploadSink::append(const char* p, std::size_t n) {
  received_ += n;
  if (received_ > app_.config().upload_limit) {
    discard();
    return too_large(app_);
  }
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      // EFBIG: a file-size limit (RLIMIT_FSIZE, a quota) is a full disk to the client too.
      const int err = errno;
      const bool full = err == ENOSPC || err == EDQUOT || err == EFBIG;
      discard();
      return full ? error_response(http::status::insufficient_storage, "disk_full", "the data folder is full; nothing was stored")
                  : error_response(http::status::internal_server_error, "cannot_store",
                                   std::string("cannot store the upload: ") + std::strerror(err));
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  // A size not known up front: the space kept free is watched as the file grows.
  if (watch_space_ && app_.data().free_space() < app_.config().min_free_space) {
    discard();
    return error_response(http::status::insufficient_storage, "disk_full",
                          "the data folder is down to the " + std::to_string(app_.config().min_free_space) +
                              " bytes kept free; nothing was stored",
                          "body");
  }
  return std::nullopt;
}

std::optional<Response> UploadSink::too_slow() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (elapsed <= app_.config().request_timeout_s) return std::nullopt;
  if (static_cast<double>(received_) >= static_cast<double>(app_.config().min_upload_rate) * elapsed) return std::nullopt;
  return error_response(http::status::request_timeout, "too_slow",
                        "the upload arrives slower than " + std::to_string(app_.config().min_upload_rate) +
                            " bytes/s; nothing was stored",
                        "body");
}

void UploadSink::hand_to(Request& request) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  request.upload_path = path_;
  std::error_code ec;
  request.upload_size = static_cast<std::size_t>(std::filesystem::file_size(path_, ec));
}

void UploadSink::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);  // stored by the route by now (a rename), or to go
    path_.clear();
  }
}

}  // namespace mimic::server
