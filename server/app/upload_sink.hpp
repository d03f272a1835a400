#pragma once
// An upload on its way to disk, held to the rules every face of mimicd holds uploads to
// (docs/api.md#limits): the upload limit, the free space kept (watched as it grows when the size
// was not given up front), a disk that fills, and the average rate after the first timeout
// period (a trickling client must not hold a slot forever). The HTTP server and the gRPC face
// both stream into one; the partial file never outlives it unless handed to the request.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "server/http/api.hpp"

namespace mimic::server {

class App;

class UploadSink {
 public:
  // `size_known`: the size was given (and checked) up front, so the free space need not be watched.
  UploadSink(App& app, bool size_known);
  ~UploadSink();
  UploadSink(const UploadSink&) = delete;
  UploadSink& operator=(const UploadSink&) = delete;

  // Creates the file (a 507 when it cannot be).
  std::optional<Response> open();
  // Appends bytes; the refusal when a rule is broken (the file is then removed).
  std::optional<Response> append(const char* data, std::size_t size);
  // After the last byte: the refusal when the whole was too slow (as append's check).
  std::optional<Response> too_slow() const;
  // Closes the file and gives it to `request` (upload_path, upload_size) for the upload route,
  // which stores it or not; the sink removes what is left when it goes.
  void hand_to(Request& request);
  std::uint64_t received() const { return received_; }

  // The 413 of an upload over the limit.
  static Response too_large(const App& app);

 private:
  void discard();
  App& app_;
  bool watch_space_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::uint64_t received_ = 0;
  int fd_ = -1;
  std::string path_;
};

}  // namespace mimic::server
