#include "learn/recording/read_ahead.hpp"

namespace mimic::recording {

ReadAhead::ReadAhead(FrameSource& source, std::size_t depth) : source_(source), depth_(depth < 1 ? 1 : depth) {
  info_ = source_.info();
  reader_ = std::thread([this] { read(); });
}

ReadAhead::~ReadAhead() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  reader_.join();
}

void ReadAhead::read() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || ready_.size() < depth_; });
      if (stop_) return;
    }
    Decoded d;
    bool more = false;
    try {
      more = source_.next(d.frame);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      finished_ = true;
      changed_.notify_all();
      return;
    }
    const RecordingInfo& info = source_.info();
    d.camera = info.camera, d.metres_per_unit = info.metres_per_unit, d.frames = info.frames;
    std::lock_guard lock(mutex_);
    if (more) ready_.push_back(std::move(d));
    else finished_ = true;
    changed_.notify_all();
    if (!more) return;
  }
}

bool ReadAhead::next(RgbdFrame& frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !ready_.empty() || finished_; });
  if (ready_.empty()) {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return false;
  }
  Decoded& d = ready_.front();
  frame = std::move(d.frame);
  info_.camera = std::move(d.camera), info_.metres_per_unit = d.metres_per_unit, info_.frames = d.frames;
  ready_.pop_front();
  changed_.notify_all();
  return true;
}

}  // namespace mimic::recording
