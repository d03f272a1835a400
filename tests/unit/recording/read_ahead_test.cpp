// ReadAhead hands over the source's frames, per-frame info and errors unchanged, and in order.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "learn/recording/read_ahead.hpp"

namespace mimic::recording {
namespace {

// Frame i carries index i and t = i / 10; after it the source's depth units are (i + 1) mm.
class CountingSource final : public FrameSource {
 public:
  CountingSource(std::size_t frames, std::size_t fail_at = SIZE_MAX) : frames_(frames), fail_at_(fail_at) {
    info_.frames = frames;
  }
  bool next(RgbdFrame& frame) override {
    if (read_ == fail_at_) throw std::runtime_error("bad frame " + std::to_string(read_));
    if (read_ == frames_) return false;
    frame.index = read_;
    frame.t = static_cast<double>(read_) / 10.0;
    frame.depth.width = static_cast<int>(read_);
    info_.metres_per_unit = 0.001 * static_cast<double>(read_ + 1);
    ++read_;
    return true;
  }
  std::atomic<std::size_t> read_{0};

 private:
  std::size_t frames_, fail_at_;
};

TEST(ReadAhead, GivesEveryFrameInOrderWithTheInfoOfItsOwnDecode) {
  CountingSource source(50);
  ReadAhead ahead(source);
  EXPECT_EQ(ahead.info().frames, 50u);
  RgbdFrame f;
  for (std::size_t i = 0; i < 50; ++i) {
    ASSERT_TRUE(ahead.next(f));
    EXPECT_EQ(f.index, i);
    EXPECT_EQ(f.depth.width, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(f.t, static_cast<double>(i) / 10.0);
    EXPECT_DOUBLE_EQ(ahead.info().metres_per_unit, 0.001 * static_cast<double>(i + 1));  // not a later frame's
  }
  EXPECT_FALSE(ahead.next(f));
  EXPECT_FALSE(ahead.next(f));
}

TEST(ReadAhead, RaisesTheSourcesErrorWhereTheBadFrameWouldHaveCome) {
  CountingSource source(50, 7);
  ReadAhead ahead(source);
  RgbdFrame f;
  for (std::size_t i = 0; i < 7; ++i) ASSERT_TRUE(ahead.next(f));
  try {
    ahead.next(f);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "bad frame 7");
  }
}

TEST(ReadAhead, ReadsABoundedDistanceAheadAndStopsWhenDropped) {
  CountingSource source(1000);
  {
    ReadAhead ahead(source, 2);
    RgbdFrame f;
    ASSERT_TRUE(ahead.next(f));
    // Bounded wait for the reader to fill its queue; it must not run further ahead than that.
    for (int i = 0; i < 2000 && source.read_ < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_LE(source.read_.load(), 4u);  // the one handed over, two queued, one being decoded
  }  // must not hang with the source unfinished
  EXPECT_LT(source.read_.load(), 1000u);
}

}  // namespace
}  // namespace mimic::recording
