#pragma once
// The frames of a demo's recording, for people to look at (the web face's filmstrip; the route
// GET /v1/demos/{id}/frames/{n}). On the first request for a recording every colour frame is
// decoded once and cached at most kCachedWidth wide as JPEG under the data folder's
// cache/frames/<sha256>/, with the frames' times and the camera (meta.json); each request then
// scales one cached frame and draws the demo's own track on it: the 21 landmarks of the sample at
// that frame's time, projected through the recording's camera. So the picture shows where the 3D
// hand that was learned from lies in the image, not a second run of the detector. mimicd builds
// the cache in a job worker process (server/jobs/job_worker.hpp): the decoders run where a crash or a
// runaway allocation costs that request alone.
#include <cstddef>
#include <array>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/hand_track.hpp"
#include "server/data/data_dir.hpp"

namespace mimic::server {

// A frame number past a recording's end; the message says how many frames it has.
class FrameNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Decodes every colour frame of `recording` (unpacked under `scratch` if an archive) into
// `folder` (which exists): the cached JPEGs and meta.json. Throws InputError for a recording that
// cannot be read.
void write_frame_cache(const std::string& recording, const std::string& scratch, const std::string& folder);

class DemoFrames {
 public:
  static constexpr int kCachedWidth = 640;
  // What builds a recording's cache into a folder: write_frame_cache in this process unless given.
  using Builder = std::function<void(const std::string& recording, const std::string& folder)>;
  explicit DemoFrames(DataDir& data, Builder build = {}) : data_(data), build_(std::move(build)) {}

  struct Frame {
    std::string jpeg;         // empty unless asked for
    double t = 0;             // seconds since the first frame
    int width = 0, height = 0;  // of the recording's colour images
    // The track's sample at this frame: none (trimmed from the track), a gap, or its landmarks'
    // pixels in the recording's image (x right, y down, pixel centres at i + 0.5).
    const HandSample* sample = nullptr;
    std::optional<std::array<Eigen::Vector2d, 21>> pixels;
  };
  // Frame `n` of the recording (`format`: archive or bag) and where `track`'s sample at its time
  // lies in it; with `jpeg_width` > 0 also the picture, that wide, the sample drawn on it unless
  // `draw` is false. Throws FrameNotFound past the end (the App answers 404 frame_not_found, field
  // "n"); InputError when the recording cannot be read.
  Frame render(const std::string& sha256, const std::string& format, std::size_t n, const HandTrack& track,
               int jpeg_width, bool draw);
  // Drops a recording's cached frames (its last demo was deleted).
  void forget(const std::string& sha256);

 private:
  // The cache folder of a recording, built first when missing (one build at a time).
  std::string cached(const std::string& sha256, const std::string& format);
  DataDir& data_;
  Builder build_;
  std::mutex building_;
};

}  // namespace mimic::server
