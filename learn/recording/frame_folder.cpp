// Folder-of-frames recordings (docs/recordings.md), read frame by frame:
//   Open3D: color/NNNNNN.jpg|png, depth/NNNNNN.png (16-bit, aligned to color), intrinsic.json or
//           camera_intrinsic.json (width, height, intrinsic_matrix column-major, depth_scale, fps)
//   TUM:    rgb.txt, depth.txt ("timestamp filename" lines, # comments), rgb/, depth/;
//           depth / 5000 = metres; frames paired by nearest timestamp within half a frame period
//           (learn/recording/frame_pairing.hpp)
// and an optional mimic.json beside either (recording_config.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/json/json_text.hpp"
#include "learn/imageio/image_header.hpp"
#include "learn/recording/recording.hpp"
#include "learn/recording/frame_pairing.hpp"
#include "learn/recording/recording_config.hpp"

namespace mimic::recording {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const std::string& why) { throw InputError("recording", why); }

nlohmann::json read_json(const fs::path& p, const std::string& name) {
  std::ifstream in(p, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_json_text(text, name);  // nesting limited (core/json/json_text.hpp)
}

// The folder holding the recording: `dir` itself, or the single folder an archive wrapped it in.
fs::path recording_root(fs::path dir) {
  for (int depth = 0; depth < 4; ++depth) {
    if (fs::exists(dir / "color") || fs::exists(dir / "rgb.txt") || fs::exists(dir / "mimic.json")) return dir;
    std::vector<fs::path> children;
    for (const auto& e : fs::directory_iterator(dir)) children.push_back(e.path());
    if (children.size() != 1 || !fs::is_directory(children[0])) break;
    dir = children[0];
  }
  return dir;
}

using FrameSize = std::optional<std::pair<int, int>>;

// A frame's declared size, before its decoder allocates: within the absolute cap, and the size
// the recording's intrinsics (or its first frame) give when known (learn/imageio/image_header.hpp).
void check_declared_size(const fs::path& p, const char* what, FrameSize expected, const char* hint = "") {
  try {
    hands::check_image_size(p.string(), what, expected);
  } catch (const InputError& e) {
    const bool other_size = e.reason().find("but the recording's frames are") != std::string::npos;
    refuse(std::string(what) + " " + p.filename().string() + " " + e.reason() + (other_size ? hint : ""));
  }
}

RgbImage decode_color(const fs::path& p, FrameSize expected) {
  check_declared_size(p, "color frame", expected);
  const cv::Mat bgr = cv::imread(p.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) refuse("color frame " + p.filename().string() + " cannot be decoded");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage out;
  out.width = rgb.cols, out.height = rgb.rows;
  out.pixels.assign(rgb.data, rgb.data + static_cast<std::size_t>(rgb.cols) * rgb.rows * 3);
  return out;
}

DepthImage decode_depth(const fs::path& p, FrameSize expected) {
  check_declared_size(p, "depth frame", expected, " (depth must be aligned to color)");
  // IMREAD_UNCHANGED keeps 16-bit PNGs bit-exact (IMREAD_COLOR would drop them to 8 bits).
  const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) refuse("depth frame " + p.filename().string() + " cannot be decoded");
  if (m.type() != CV_16UC1)
    refuse("depth frame " + p.filename().string() + " is not a 16-bit single-channel image" +
           (m.depth() == CV_8U ? " (8-bit depth loses the range; export depth as 16-bit PNG)" : ""));
  DepthImage d;
  d.width = m.cols, d.height = m.rows;
  d.data.resize(static_cast<std::size_t>(m.cols) * m.rows);
  for (int y = 0; y < m.rows; ++y) std::copy_n(m.ptr<std::uint16_t>(y), m.cols, d.data.data() + static_cast<std::size_t>(y) * m.cols);
  return d;
}

struct FramePaths {
  double t;
  fs::path color, depth;
};

class FolderSource final : public FrameSource {
 public:
  FolderSource(RecordingInfo info, std::vector<FramePaths> frames, std::optional<std::pair<int, int>> expected_size)
      : frames_(std::move(frames)), expected_size_(expected_size) {
    info_ = std::move(info);
    info_.frames = frames_.size();
  }

  bool next(RgbdFrame& frame) override {
    if (next_ >= frames_.size()) return false;
    const auto& f = frames_[next_];
    frame.index = next_++;
    frame.t = f.t - frames_.front().t;
    // The first frame's size holds for the others when the intrinsics give none.
    const FrameSize size = expected_size_ ? expected_size_ : first_size_;
    frame.color = decode_color(f.color, size);
    frame.depth = decode_depth(f.depth, size);
    if (!first_size_) first_size_ = std::make_pair(frame.color.width, frame.color.height);
    if (auto* fov = std::get_if<FovCamera>(&info_.camera.intrinsics); fov && fov->width == 0)
      fov->width = frame.color.width, fov->height = frame.color.height;
    if (frame.color.width != frame.depth.width || frame.color.height != frame.depth.height)
      refuse("frame " + std::to_string(frame.index) + ": color is " + std::to_string(frame.color.width) + "x" +
             std::to_string(frame.color.height) + " but depth is " + std::to_string(frame.depth.width) + "x" +
             std::to_string(frame.depth.height) + " (depth must be aligned to color)");
    if (expected_size_ && (frame.color.width != expected_size_->first || frame.color.height != expected_size_->second))
      refuse("frame " + std::to_string(frame.index) + " is " + std::to_string(frame.color.width) + "x" +
             std::to_string(frame.color.height) + " but the intrinsics are for " + std::to_string(expected_size_->first) +
             "x" + std::to_string(expected_size_->second));
    return true;
  }

 private:
  std::vector<FramePaths> frames_;
  std::optional<std::pair<int, int>> expected_size_;
  FrameSize first_size_;
  std::size_t next_ = 0;
};

std::vector<fs::path> files_in(const fs::path& dir, std::initializer_list<const char*> extensions) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* x : extensions)
      if (ext == x) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Open3D: frames pair by file stem; intrinsics from intrinsic.json (or camera_intrinsic.json).
std::vector<FramePaths> open3d_frames(const fs::path& root, RecordingInfo& info, const RecordingConfig& config,
                                      std::optional<std::pair<int, int>>& size) {
  const auto colors = files_in(root / "color", {".jpg", ".jpeg", ".png"});
  const auto depths = files_in(root / "depth", {".png"});
  if (colors.empty()) refuse("no color frames (color/*.jpg or *.png)");
  if (depths.empty()) refuse("no depth frames (depth/*.png)");
  std::map<std::string, fs::path> depth_by_stem;
  for (const auto& d : depths) depth_by_stem[d.stem().string()] = d;
  double fps = 30;
  std::optional<PinholeCamera> pinhole;
  for (const char* name : {"intrinsic.json", "camera_intrinsic.json"}) {
    const fs::path p = root / name;
    if (!fs::exists(p)) continue;
    const auto j = read_json(p, name);
    try {
      const auto m = j.at("intrinsic_matrix").get<std::vector<double>>();
      if (m.size() != 9) throw InputError(std::string(name) + ".intrinsic_matrix", "must have 9 elements");
      PinholeCamera c;  // column-major: [fx, 0, 0, 0, fy, 0, cx, cy, 1]
      c.fx = m[0], c.fy = m[4], c.cx = m[6], c.cy = m[7];
      c.width = j.at("width").get<int>(), c.height = j.at("height").get<int>();
      if (!(c.fx > 0 && c.fy > 0) || c.width < 1 || c.height < 1)
        throw InputError(std::string(name), "focal lengths and image size must be positive");
      pinhole = c;
      if (j.contains("depth_scale")) info.metres_per_unit = 1.0 / j.at("depth_scale").get<double>();
      if (j.contains("fps")) fps = j.at("fps").get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(name, std::string("unreadable intrinsics: ") + e.what());
    }
    if (!(info.metres_per_unit > 0 && std::isfinite(info.metres_per_unit))) throw InputError(std::string(name) + ".depth_scale", "must be positive");
    if (!(fps > 0)) throw InputError(std::string(name) + ".fps", "must be positive");
    break;
  }
  if (config.fps) fps = *config.fps;
  if (!config.camera) {
    if (!pinhole) refuse("no intrinsics: add intrinsic.json (Open3D) or a camera in mimic.json");
    info.camera.intrinsics = *pinhole;
    size = std::make_pair(pinhole->width, pinhole->height);
  }
  std::vector<FramePaths> frames;
  for (const auto& c : colors) {
    const auto it = depth_by_stem.find(c.stem().string());
    if (it == depth_by_stem.end()) refuse("color frame " + c.filename().string() + " has no depth frame (depth/" + c.stem().string() + ".png)");
    frames.push_back({static_cast<double>(frames.size()) / fps, c, it->second});
  }
  if (!config.timestamps.empty()) {
    if (config.timestamps.size() != frames.size())
      throw InputError("mimic.json.timestamps", "has " + std::to_string(config.timestamps.size()) + " times for " +
                                                    std::to_string(frames.size()) + " frames");
    for (std::size_t i = 0; i < frames.size(); ++i) frames[i].t = config.timestamps[i];
  }
  return frames;
}

// TUM: "timestamp filename" lines; # comments.
std::vector<std::pair<double, fs::path>> tum_list(const fs::path& root, const std::string& name) {
  std::ifstream in(root / name);
  if (!in) refuse("TUM layout without " + name);
  std::vector<std::pair<double, fs::path>> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double t;
    std::string file;
    if (!(s >> t >> file)) throw InputError(name, "line " + std::to_string(n) + ": expected 'timestamp filename'");
    // Inside the recording only: "/etc/x" would replace the root, ".." leave it. The error_code
    // overload: a name too long for the file system is a missing file, not an exception.
    const fs::path rel(file);
    std::error_code ec;
    if (rel.is_absolute() || file.find("..") != std::string::npos || !fs::is_regular_file(root / rel, ec))
      throw InputError(name, "line " + std::to_string(n) + ": no file " + file + " in the recording");
    const fs::path p = root / rel;
    out.emplace_back(t, p);
  }
  std::vector<double> times;
  for (const auto& [t, p] : out) times.push_back(t);
  check_timestamps(times, name);
  return out;
}

std::vector<FramePaths> tum_frames(const fs::path& root, RecordingInfo& info, const RecordingConfig& config) {
  const auto rgb = tum_list(root, "rgb.txt");
  const auto depth = tum_list(root, "depth.txt");
  if (rgb.empty()) refuse("rgb.txt lists no frames");
  if (depth.empty()) refuse("depth.txt lists no frames");
  info.metres_per_unit = 1.0 / 5000;
  if (!config.camera) {
    // TUM's files carry no intrinsics; its documented defaults (fr1/2/3 differ: say them in mimic.json).
    PinholeCamera c;
    c.fx = c.fy = 525, c.cx = 319.5, c.cy = 239.5, c.width = 640, c.height = 480;
    info.camera.intrinsics = c;
  }
  std::vector<double> color_t, depth_t;
  for (const auto& f : rgb) color_t.push_back(f.first);
  for (const auto& f : depth) depth_t.push_back(f.first);
  const std::optional<double> declared = config.fps ? std::optional(1.0 / *config.fps) : std::nullopt;
  const double tolerance = pairing_tolerance(declared ? declared : median_period(color_t),
                                             declared ? declared : median_period(depth_t));
  const Pairing pairing = pair_frames(color_t, depth_t, tolerance);
  std::vector<FramePaths> frames;
  for (std::size_t i = 0; i < rgb.size(); ++i)
    if (const auto j = pairing.depth_of[i]) frames.push_back({rgb[i].first, rgb[i].second, depth[*j].second});
  if (frames.empty()) refuse(no_pairs_message(rgb.size(), depth.size(), tolerance, pairing.nearest_gap));
  return frames;
}

}  // namespace

std::unique_ptr<FrameSource> open_frame_folder(const std::string& folder) {
  const fs::path root = recording_root(folder);
  RecordingConfig config;
  if (fs::exists(root / "mimic.json")) config = parse_recording_config(read_json(root / "mimic.json", "mimic.json"));
  RecordingInfo info;
  std::optional<std::pair<int, int>> size;
  std::vector<FramePaths> frames;
  if (fs::exists(root / "rgb.txt")) {
    info.layout = "tum";
    frames = tum_frames(root, info, config);
  } else if (fs::is_directory(root / "color")) {
    info.layout = "open3d";
    frames = open3d_frames(root, info, config, size);
  } else {
    refuse("not a recording: expected color/ and depth/ (Open3D) or rgb.txt and depth.txt (TUM)");
  }
  if (config.camera) {
    info.camera.intrinsics = *config.camera;
    size.reset();
    std::visit([&](const auto& c) { if (c.width > 0) size = std::make_pair(c.width, c.height); }, *config.camera);
  }
  if (config.depth_scale) info.metres_per_unit = 1.0 / *config.depth_scale;
  if (config.camera_to_base) info.camera.camera_to_base = *config.camera_to_base;
  if (config.hand) info.hand = *config.hand;
  if (config.landmarks) {
    if (config.landmarks->size() != frames.size())
      throw InputError("mimic.json.landmarks", "has " + std::to_string(config.landmarks->size()) + " frames, the recording " +
                                                   std::to_string(frames.size()));
    info.landmarks = std::move(*config.landmarks);
  }
  return std::make_unique<FolderSource>(std::move(info), std::move(frames), size);
}

}  // namespace mimic::recording
