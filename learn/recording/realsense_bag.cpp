#include "learn/recording/realsense_bag.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "learn/imageio/image_header.hpp"
#include "learn/recording/depth_align.hpp"
#include "learn/recording/frame_pairing.hpp"
#include "learn/recording/recording_kind.hpp"

namespace mimic::recording {
namespace {

[[noreturn]] void refuse(const std::string& why) { throw InputError("recording", why); }

// Bounds-checked little-endian reads over a raw ROS message.
class Cursor {
 public:
  Cursor(const std::vector<std::uint8_t>& d, std::string what) : d_(d), what_(std::move(what)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, d_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(d_.data()) + at_, n);
    at_ += n;
    return s;
  }
  std::pair<std::size_t, std::size_t> bytes() {  // (offset, length) of a uint8[]
    const auto n = get<std::uint32_t>();
    need(n);
    const std::size_t start = at_;
    at_ += n;
    return {start, n};
  }
  std::size_t left() const { return d_.size() - at_; }

 private:
  void need(std::size_t n) const {
    if (n > d_.size() - at_) refuse("truncated " + what_ + " message in the .bag");
  }
  const std::vector<std::uint8_t>& d_;
  std::string what_;
  std::size_t at_ = 0;
};

std::vector<std::uint8_t> raw_bytes(const rosbag::MessageInstance& m) {
  std::vector<std::uint8_t> buf(m.size());
  ros::serialization::OStream stream(buf.data(), static_cast<std::uint32_t>(buf.size()));
  m.write(stream);
  return buf;
}

struct Header {
  double stamp = 0;
};
Header read_header(Cursor& c) {
  Header h;
  c.get<std::uint32_t>();  // seq
  const auto sec = c.get<std::uint32_t>(), nsec = c.get<std::uint32_t>();
  h.stamp = sec + nsec * 1e-9;
  c.string();  // frame_id
  return h;
}

PinholeCamera read_camera_info(const std::vector<std::uint8_t>& d) {
  Cursor c(d, "camera_info");
  read_header(c);
  PinholeCamera cam;
  cam.height = static_cast<int>(c.get<std::uint32_t>());
  cam.width = static_cast<int>(c.get<std::uint32_t>());
  const std::string model = c.string();
  const auto n = c.get<std::uint32_t>();
  std::vector<double> D(n);
  for (auto& v : D) v = c.get<double>();
  double K[9];
  for (double& v : K) v = c.get<double>();
  cam.fx = K[0], cam.cx = K[2], cam.fy = K[4], cam.cy = K[5];
  if (!(cam.fx > 0 && cam.fy > 0) || cam.width < 1 || cam.height < 1) refuse("camera_info without usable intrinsics");
  const hands::ImageSizeCap cap;
  if (cam.width > cap.max_side || cam.height > cap.max_side ||
      static_cast<std::uint64_t>(cam.width) * static_cast<std::uint64_t>(cam.height) > cap.max_pixels)
    refuse("camera_info declares " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
           " pixels, more than a frame may have (" + std::to_string(cap.max_pixels) + " pixels, " +
           std::to_string(cap.max_side) + " a side)");
  if (D.size() >= 5) cam.distortion = {D[0], D[1], D[2], D[3], D[4], model == "Inverse Brown Conrady"};
  if (!cam.distortion.is_zero() && model != "Brown Conrady" && model != "Inverse Brown Conrady" && model != "plumb_bob")
    refuse("unsupported distortion model '" + model + "'");
  return cam;
}

// realsense_msgs/StreamInfo: uint32 fps, string encoding, bool is_recommended.
std::optional<double> read_stream_fps(const std::vector<std::uint8_t>& d) {
  Cursor c(d, "stream info");
  const auto fps = c.get<std::uint32_t>();
  return fps > 0 ? std::optional<double>(fps) : std::nullopt;
}

struct ImageMsg {
  double stamp = 0;     // the clock frames pair and are timed by: header stamp or bag time
  double header = 0;    // header.stamp, the sensor's clock
  double bag_time = 0;  // when the recorder wrote it, one clock for every stream
  int width = 0, height = 0;
  std::string encoding;
  std::uint32_t step = 0;
  std::size_t data_at = 0, data_len = 0;
  std::optional<float> depth_units;  // appended by librealsense >= 2.49
  std::vector<std::uint8_t> raw;
};
ImageMsg read_image(const rosbag::MessageInstance& m) {
  ImageMsg im;
  im.raw = raw_bytes(m);
  Cursor c(im.raw, "image");
  im.header = read_header(c).stamp;
  im.bag_time = m.getTime().toSec();
  im.stamp = im.header;
  im.height = static_cast<int>(c.get<std::uint32_t>());
  im.width = static_cast<int>(c.get<std::uint32_t>());
  im.encoding = c.string();
  if (c.get<std::uint8_t>() != 0) refuse("big-endian images are not supported");
  im.step = c.get<std::uint32_t>();
  std::tie(im.data_at, im.data_len) = c.bytes();
  if (c.left() >= 4) im.depth_units = c.get<float>();
  if (im.width < 1 || im.height < 1) refuse("an image message without pixels");
  return im;
}

RgbImage decode_color(const ImageMsg& im) {
  int channels = 0;
  bool bgr = false;
  if (im.encoding == "rgb8") channels = 3;
  else if (im.encoding == "bgr8") channels = 3, bgr = true;
  else if (im.encoding == "rgba8") channels = 4;
  else if (im.encoding == "bgra8") channels = 4, bgr = true;
  else refuse("colour encoding '" + im.encoding + "' is not supported (rgb8, bgr8, rgba8, bgra8)");
  if (im.step < static_cast<std::uint32_t>(im.width * channels) || im.data_len < static_cast<std::size_t>(im.step) * im.height)
    refuse("colour image data shorter than its size");
  RgbImage out;
  out.width = im.width, out.height = im.height;
  out.pixels.resize(static_cast<std::size_t>(im.width) * im.height * 3);
  for (int y = 0; y < im.height; ++y) {
    const std::uint8_t* row = im.raw.data() + im.data_at + static_cast<std::size_t>(y) * im.step;
    for (int x = 0; x < im.width; ++x) {
      std::uint8_t* o = out.pixels.data() + (static_cast<std::size_t>(y) * im.width + x) * 3;
      const std::uint8_t* p = row + static_cast<std::size_t>(x) * channels;
      o[0] = p[bgr ? 2 : 0], o[1] = p[1], o[2] = p[bgr ? 0 : 2];
    }
  }
  return out;
}

DepthImage decode_depth(const ImageMsg& im) {
  if (im.encoding != "mono16" && im.encoding != "16UC1") refuse("depth encoding '" + im.encoding + "' is not supported (mono16, 16UC1)");
  if (im.step < static_cast<std::uint32_t>(im.width * 2) || im.data_len < static_cast<std::size_t>(im.step) * im.height)
    refuse("depth image data shorter than its size");
  DepthImage d;
  d.width = im.width, d.height = im.height;
  d.data.resize(static_cast<std::size_t>(im.width) * im.height);
  for (int y = 0; y < im.height; ++y)
    std::memcpy(d.data.data() + static_cast<std::size_t>(y) * im.width, im.raw.data() + im.data_at + static_cast<std::size_t>(y) * im.step,
                static_cast<std::size_t>(im.width) * 2);
  return d;
}

class BagSource final : public FrameSource {
 public:
  BagSource(const std::string& path, const BagLimits& limits) {
    try {
      check_bag_structure(path, limits);  // rosbag_storage trusts the lengths it reads
      bag_.open(path, rosbag::bagmode::Read);
      read_static();
      view_ = std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery({color_topic_, depth_topic_}));
      info_.frames = 0;
      for (auto it = view_->begin(); it != view_->end(); ++it) {
        const bool color = it->getTopic() == color_topic_;
        info_.frames += color;
        depth_frames_ += !color;
      }
      choose_clock();
      it_ = view_->begin();
    } catch (const rosbag::BagException& e) {
      refuse(std::string("corrupt or truncated .bag: ") + e.what());
    }
  }

  bool next(RgbdFrame& frame) override {
    try {
      return next_pair(frame);
    } catch (const rosbag::BagException& e) {
      refuse(std::string("corrupt or truncated .bag: ") + e.what());
    }
  }

 private:
  void read_static() {
    std::optional<PinholeCamera> color_cam, depth_cam;
    for (const auto* c : rosbag::View(bag_).getConnections()) {
      const std::string& t = c->topic;
      if (t.ends_with("/Color_0/image/data")) color_topic_ = t;
      if (t.ends_with("/Depth_0/image/data")) depth_topic_ = t;
    }
    if (color_topic_.empty()) refuse("the .bag has no colour stream (Color_0/image/data)");
    if (depth_topic_.empty()) refuse("the .bag has no depth stream (Depth_0/image/data)");
    const std::string color_base = color_topic_.substr(0, color_topic_.size() - std::string("/image/data").size());
    const std::string depth_base = depth_topic_.substr(0, depth_topic_.size() - std::string("/image/data").size());
    for (const auto& m : rosbag::View(bag_)) {
      const std::string& t = m.getTopic();
      if (t == color_base + "/info") color_fps_ = read_stream_fps(raw_bytes(m));
      else if (t == depth_base + "/info") depth_fps_ = read_stream_fps(raw_bytes(m));
      else if (t == color_base + "/info/camera_info") color_cam = read_camera_info(raw_bytes(m));
      else if (t == depth_base + "/info/camera_info") depth_cam = read_camera_info(raw_bytes(m));
      else if (t.ends_with("/option/Depth_Units/value") || t.ends_with("/option/Depth Units/value")) {
        const auto d = raw_bytes(m);
        Cursor c(d, "depth units");
        units_ = c.get<float>();
        units_from_option_ = true;
      } else if (t == color_base + "/tf/0") {
        const auto d = raw_bytes(m);
        Cursor c(d, "transform");
        Eigen::Vector3d tr;
        for (int k = 0; k < 3; ++k) tr[k] = c.get<double>();
        double q[4];
        for (double& v : q) v = c.get<double>();  // x, y, z, w (q and -q: the same rotation)
        depth_to_color_.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
        depth_to_color_.translation() = tr;
      }
    }
    if (!color_cam) refuse("the .bag has no colour camera_info: no intrinsics");
    if (!depth_cam) refuse("the .bag has no depth camera_info: no intrinsics");
    if (!(units_ > 0 && std::isfinite(units_))) refuse("the .bag's depth units are not positive");
    color_camera_ = *color_cam, depth_camera_ = *depth_cam;
    info_.layout = "realsense_bag";
    info_.camera.intrinsics = color_camera_;
    info_.metres_per_unit = units_;
  }

  // Which clock pairs the streams, from the first frames of each: the header stamps (the
  // sensors' clocks) when they pair, else the bag's time (the recorder's one clock: a D435's
  // colour and depth stamps can come from two clocks 100 ms apart). The tolerance is half the
  // slower stream's period: its declared fps, else the stamps' median spacing.
  void choose_clock() {
    constexpr std::size_t kProbe = 30;
    std::vector<double> color_header, depth_header, color_bag, depth_bag;
    for (auto it = view_->begin(); it != view_->end(); ++it) {
      const bool color = it->getTopic() == color_topic_;
      if ((color ? color_header : depth_header).size() >= kProbe) {
        if (color_header.size() >= kProbe && depth_header.size() >= kProbe) break;
        continue;
      }
      const ImageMsg im = read_image(*it);
      (color ? color_header : depth_header).push_back(im.header);
      (color ? color_bag : depth_bag).push_back(im.bag_time);
    }
    auto period = [](std::optional<double> fps, const std::vector<double>& stamps) {
      return fps ? std::optional(1.0 / *fps) : median_period(stamps);
    };
    tolerance_ = pairing_tolerance(period(color_fps_, color_header), period(depth_fps_, depth_header));
    const Pairing by_header = pair_frames(color_header, depth_header, tolerance_);
    const Pairing by_bag = pair_frames(color_bag, depth_bag, tolerance_);
    use_bag_time_ = by_bag.paired > by_header.paired;
  }

  // Pairs each colour frame with the nearest depth frame (within the tolerance) as the view streams by.
  bool next_pair(RgbdFrame& frame) {
    while (it_ != view_->end()) {
      const auto& m = *it_;
      const bool is_color = m.getTopic() == color_topic_;
      ImageMsg im = read_image(m);
      if (use_bag_time_) im.stamp = im.bag_time;
      ++it_;
      if (is_color) {
        if (pending_color_ && emit(frame, *pending_color_, std::nullopt)) {
          pending_color_ = std::move(im);
          return true;
        }
        pending_color_ = std::move(im);
      } else {
        std::optional<ImageMsg> depth = std::move(im);
        if (pending_color_) {
          // The nearer of the previous and this depth frame.
          const bool prev_better = last_depth_ && std::abs(last_depth_->stamp - pending_color_->stamp) <
                                                      std::abs(depth->stamp - pending_color_->stamp);
          ImageMsg color = std::move(*pending_color_);
          pending_color_.reset();
          const bool ok = emit(frame, color, prev_better ? last_depth_ : depth);
          last_depth_ = std::move(depth);
          if (ok) return true;
        } else {
          last_depth_ = std::move(depth);
        }
      }
    }
    if (pending_color_) {
      ImageMsg color = std::move(*pending_color_);
      pending_color_.reset();
      if (emit(frame, color, std::nullopt)) return true;
    }
    if (emitted_ == 0)
      refuse(no_pairs_message(info_.frames, depth_frames_, tolerance_, nearest_gap_) +
             (use_bag_time_ ? ", by the bag's time" : ", by header stamps"));
    return false;
  }

  // Builds the frame; false when no depth frame lies within the tolerance (the colour frame is skipped).
  bool emit(RgbdFrame& frame, const ImageMsg& color, const std::optional<ImageMsg>& depth_msg) {
    const ImageMsg* depth = depth_msg ? &*depth_msg : (last_depth_ ? &*last_depth_ : nullptr);
    if (!depth) return false;
    const double gap = std::abs(depth->stamp - color.stamp);
    if (nearest_gap_ < 0 || gap < nearest_gap_) nearest_gap_ = gap;
    if (gap > tolerance_) return false;
    if (first_stamp_ < 0) first_stamp_ = color.stamp;
    if (color.stamp <= last_stamp_) refuse("frame timestamps must increase (colour frame at " + std::to_string(color.stamp) + " s)");
    last_stamp_ = color.stamp;
    frame.index = emitted_++;
    frame.t = color.stamp - first_stamp_;
    frame.color = decode_color(color);
    if (frame.color.width != color_camera_.width || frame.color.height != color_camera_.height)
      refuse("colour frames are not the size their camera_info gives");
    if (!units_from_option_ && depth->depth_units && *depth->depth_units > 0) {
      // No Depth_Units option: the units librealsense appends to each depth frame.
      units_ = *depth->depth_units;
      info_.metres_per_unit = units_;
    }
    const DepthImage raw = decode_depth(*depth);
    if (raw.width != depth_camera_.width || raw.height != depth_camera_.height)
      refuse("depth frames are not the size their camera_info gives");
    frame.depth = align_depth_to_color(raw, depth_camera_, color_camera_, depth_to_color_, units_);
    return true;
  }

  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  std::string color_topic_, depth_topic_;
  PinholeCamera color_camera_, depth_camera_;
  Eigen::Isometry3d depth_to_color_ = Eigen::Isometry3d::Identity();
  double units_ = 0.001;  // RealSense's default when the bag says nothing
  bool units_from_option_ = false;  // a Depth Units option overrides the per-frame units
  std::optional<double> color_fps_, depth_fps_;  // from the streams' StreamInfo
  std::size_t depth_frames_ = 0;
  double tolerance_ = 0.020;
  bool use_bag_time_ = false;
  double nearest_gap_ = -1;
  std::optional<ImageMsg> pending_color_, last_depth_;
  double first_stamp_ = -1, last_stamp_ = -1;
  std::size_t emitted_ = 0;
};

}  // namespace

bool looks_like_bag(const std::string& path) { return sniff_recording(path) == RecordingKind::bag; }

std::unique_ptr<FrameSource> open_realsense_bag(const std::string& path, const BagLimits& limits) {
  return std::make_unique<BagSource>(path, limits);
}

}  // namespace mimic::recording
