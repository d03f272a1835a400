#pragma once
// ReadAhead: a FrameSource that decodes the next frames of another on a thread of its own, so
// that decoding (PNG, depth alignment, bag chunks) overlaps the hand models' work on the frame
// before. Frames, their order, the per-frame RecordingInfo updates and the errors are those of
// the source: an error is raised by the next() that would have returned the bad frame.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include "learn/recording/recording.hpp"

namespace mimic::recording {

class ReadAhead final : public FrameSource {
 public:
  // `source` must outlive this object and is read only by its thread from here on.
  explicit ReadAhead(FrameSource& source, std::size_t depth = 2);
  ~ReadAhead() override;
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  bool next(RgbdFrame& frame) override;

 private:
  struct Decoded {
    RgbdFrame frame;
    CameraModel camera;  // what the source knew after decoding this frame
    double metres_per_unit = 0;
    std::size_t frames = 0;
  };
  void read();

  FrameSource& source_;
  const std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Decoded> ready_;
  bool finished_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread reader_;
};

}  // namespace mimic::recording
