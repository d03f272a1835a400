#include "server/data/demo_frames.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "learn/imageio/thumbnail.hpp"
#include "learn/recording/open_recording.hpp"

namespace mimic::server {
namespace fs = std::filesystem;
using Json = nlohmann::json;
namespace {

constexpr int kJpegQuality = 80;

std::string frame_file(const std::string& dir, std::size_t n) {
  char name[32];
  std::snprintf(name, sizeof name, "/%06zu.jpg", n);
  return dir + name;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// The camera as meta.json keeps it: what the overlay needs to project the track.
Json camera_json(const CameraModel& c) {
  Json j;
  if (const auto* fov = std::get_if<FovCamera>(&c.intrinsics)) {
    j = {{"model", "fov"}, {"mount_height", fov->mount_height}, {"fov_x_deg", fov->fov_x_deg},
         {"fov_y_deg", fov->fov_y_deg}, {"width", fov->width}, {"height", fov->height}};
  } else {
    const auto& p = std::get<PinholeCamera>(c.intrinsics);
    const auto& d = p.distortion;
    j = {{"model", "pinhole"}, {"fx", p.fx}, {"fy", p.fy}, {"cx", p.cx}, {"cy", p.cy}, {"width", p.width},
         {"height", p.height}, {"distortion", {d.k1, d.k2, d.p1, d.p2, d.k3}}, {"inverse_distortion", d.inverse}};
  }
  Json m = Json::array();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m.push_back(c.camera_to_base.matrix()(r, k));
  j["camera_to_base"] = m;
  return j;
}

CameraModel camera_from_json(const Json& j) {
  CameraModel c;
  if (j.at("model") == "fov") {
    c.intrinsics = FovCamera{j.at("mount_height"), j.at("fov_x_deg"), j.at("fov_y_deg"), j.at("width"), j.at("height")};
  } else {
    const Json& d = j.at("distortion");
    c.intrinsics = PinholeCamera{j.at("fx"), j.at("fy"), j.at("cx"), j.at("cy"), j.at("width"), j.at("height"),
                                 BrownConrady{d.at(0), d.at(1), d.at(2), d.at(3), d.at(4), j.at("inverse_distortion")}};
  }
  const Json& m = j.at("camera_to_base");
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) c.camera_to_base.matrix()(r, k) = m.at(static_cast<std::size_t>(4 * r + k)).get<double>();
  return c;
}

// The sample observed (or filled in) at time t, within half a frame period.
const HandSample* sample_at(const HandTrack& track, double t, double half_period) {
  const HandSample* best = nullptr;
  double best_dt = half_period;
  for (const HandSample& s : track.samples) {
    const double dt = std::abs(s.t - t);
    if (dt <= best_dt) best = &s, best_dt = dt;
  }
  return best;
}

}  // namespace

void write_frame_cache(const std::string& recording, const std::string& scratch, const std::string& folder) {
  const auto source = recording::open_recording(recording, scratch);
  recording::RgbdFrame frame;
  Json times = Json::array();
  while (source->next(frame)) {
    write_file(frame_file(folder, times.size()), hands::encode_jpeg(hands::scaled_to_width(frame.color, DemoFrames::kCachedWidth), kJpegQuality));
    times.push_back(frame.t);
  }
  const Json meta = {{"frames", times.size()}, {"t", times}, {"camera", camera_json(source->info().camera)}};
  write_file(folder + "/meta.json", meta.dump());
}

std::string DemoFrames::cached(const std::string& sha256, const std::string& format) {
  const std::string dir = data_.frames_cache_dir() + "/" + sha256;
  if (fs::exists(dir + "/meta.json")) return dir;
  std::lock_guard lock(building_);
  if (fs::exists(dir + "/meta.json")) return dir;  // built while this request waited
  // Built beside its final name and renamed into place: a folder there is always whole.
  const std::string building = dir + ".part-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(building, ec);
  fs::create_directories(building);
  try {
    const std::string recording = data_.recording_path(sha256, format);
    if (build_) build_(recording, building);
    else write_frame_cache(recording, data_.scratch_dir(), building);
    if (!fs::exists(building + "/meta.json")) throw std::runtime_error("the frame cache was not built");
    fs::rename(building, dir, ec);
    if (ec && !fs::exists(dir + "/meta.json")) throw std::runtime_error("cannot store the cached frames: " + ec.message());
  } catch (const InputError& e) {
    fs::remove_all(building, ec);
    // The reader may name the file it was given: not the machine's paths in a reply.
    std::string why = e.reason();
    for (const std::string& path : {data_.recording_path(sha256, format), data_.scratch_dir()})
      for (auto at = why.find(path); at != std::string::npos; at = why.find(path)) why.replace(at, path.size(), "the recording");
    throw InputError(e.field(), why);
  } catch (...) {
    fs::remove_all(building, ec);
    throw;
  }
  fs::remove_all(building, ec);  // another instance's rename won
  return dir;
}

DemoFrames::Frame DemoFrames::render(const std::string& sha256, const std::string& format, std::size_t n,
                                     const HandTrack& track, int jpeg_width, bool draw) {
  const std::string dir = cached(sha256, format);
  const Json meta = Json::parse(read_stored_file(dir + "/meta.json"));
  const std::size_t frames = meta.at("frames");
  if (n >= frames)
    throw FrameNotFound("the recording has " + std::to_string(frames) + " frames (0 to " + std::to_string(frames - 1) + ")");
  const CameraModel camera = camera_from_json(meta.at("camera"));
  const Json& times = meta.at("t");
  Frame out;
  out.t = times.at(n);
  out.width = camera.width(), out.height = camera.height();
  const double period =
      frames > 1 ? (times.back().get<double>() - times.front().get<double>()) / static_cast<double>(frames - 1) : 1.0;
  out.sample = sample_at(track, out.t, 0.5 * period);
  if (out.sample && out.sample->landmarks && (out.sample->valid || out.sample->interpolated)) {
    std::array<Eigen::Vector2d, 21> px;
    for (int k = 0; k < 21; ++k) px[k] = camera.pixel_of((*out.sample->landmarks)[k]);
    out.pixels = px;
  }
  if (jpeg_width <= 0) return out;

  RgbImage image = hands::decode_image(read_stored_file(frame_file(dir, n)));
  char caption[96];
  std::snprintf(caption, sizeof caption, "frame %zu  t %.2f s", n, out.t);
  std::string text = caption;
  if (draw && out.pixels) {
    const double scale = static_cast<double>(image.width) / camera.width();  // the cached frame is smaller
    std::array<Eigen::Vector2d, 21> px = *out.pixels;
    for (auto& p : px) p *= scale;
    hands::draw_hand(image, px, out.sample->interpolated);
    if (out.sample->interpolated) text += "  (filled in)";
  } else if (draw && !out.sample) {
    text += "  (trimmed from the track)";
  } else if (draw && !out.pixels) {
    text += std::string("  no hand: ") + to_string(out.sample->gap);
  }
  image = hands::scaled_to_width(image, jpeg_width);
  hands::draw_caption(image, text);
  out.jpeg = hands::encode_jpeg(image, kJpegQuality);
  return out;
}

void DemoFrames::forget(const std::string& sha256) {
  std::error_code ec;
  fs::remove_all(data_.frames_cache_dir() + "/" + sha256, ec);
}

}  // namespace mimic::server
