#include "learn/recording/recording_config.hpp"

#include <cmath>

#include "core/json/json_reader.hpp"

namespace mimic::recording {
using namespace json_detail;

HandChoice parse_hand_choice(const std::string& s, const std::string& field) {
  if (s == "largest") return HandChoice::largest;
  if (s == "left") return HandChoice::left;
  if (s == "right") return HandChoice::right;
  throw InputError(field, "must be largest, left or right, not '" + s + "'");
}

const char* to_string(HandChoice h) {
  switch (h) {
    case HandChoice::largest: return "largest";
    case HandChoice::left: return "left";
    case HandChoice::right: return "right";
  }
  return "largest";
}

void check_timestamps(const std::vector<double>& t, const std::string& field) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw InputError(field, "timestamps must be finite");
    if (i && !(t[i] > t[i - 1]))
      throw InputError(field, "timestamps must increase (frame " + std::to_string(i) + " is not after frame " +
                                  std::to_string(i - 1) + ")");
  }
}

namespace {

const std::string kRoot = "mimic.json";

double positive(const Json& obj, const std::string& key, const std::string& path) {
  const double v = number(member(obj, key, path), join(path, key));
  if (!(v > 0)) throw InputError(join(path, key), "must be positive");
  return v;
}

void check_keys(const Json& obj, std::initializer_list<const char*> allowed, const std::string& path) {
  for (const auto& [k, v] : obj.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) throw InputError(join(path, k), "is not a known key");
  }
}

std::variant<FovCamera, PinholeCamera> camera(const Json& j, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "must be an object");
  const std::string model = string(member(j, "model", path), join(path, "model"));
  if (model == "pinhole") {
    check_keys(j, {"model", "fx", "fy", "cx", "cy", "width", "height", "distortion"}, path);
    PinholeCamera c;
    c.fx = positive(j, "fx", path), c.fy = positive(j, "fy", path);
    c.cx = number(member(j, "cx", path), join(path, "cx")), c.cy = number(member(j, "cy", path), join(path, "cy"));
    c.width = integer(member(j, "width", path), join(path, "width"));
    c.height = integer(member(j, "height", path), join(path, "height"));
    if (j.contains("distortion")) {
      const auto d = numbers(j["distortion"], join(path, "distortion"));
      if (d.size() != 5) throw InputError(join(path, "distortion"), "must be [k1, k2, p1, p2, k3]");
      c.distortion = {d[0], d[1], d[2], d[3], d[4]};
    }
    if (c.width < 1 || c.height < 1) throw InputError(join(path, "width"), "image size must be positive");
    return c;
  }
  if (model == "fov") {
    check_keys(j, {"model", "mount_height", "fov_x_deg", "fov_y_deg", "width", "height"}, path);
    FovCamera c;
    c.mount_height = positive(j, "mount_height", path);
    c.fov_x_deg = positive(j, "fov_x_deg", path), c.fov_y_deg = positive(j, "fov_y_deg", path);
    if (c.fov_x_deg >= 180 || c.fov_y_deg >= 180) throw InputError(join(path, "fov_x_deg"), "must be below 180 degrees");
    // Without a size, the frames' own size is used (0 until the first frame is read).
    c.width = j.contains("width") ? integer(j["width"], join(path, "width")) : 0;
    c.height = j.contains("height") ? integer(j["height"], join(path, "height")) : 0;
    return c;
  }
  throw InputError(join(path, "model"), "must be pinhole or fov, not '" + model + "'");
}

}  // namespace

RecordingConfig parse_recording_config(const Json& j) {
  if (!j.is_object()) throw InputError(kRoot, "must be a JSON object");
  check_keys(j, {"kind", "schema_version", "camera", "depth_scale", "fps", "timestamps", "camera_to_base", "hand", "landmarks"}, kRoot);
  if (j.contains("kind") && string(j["kind"], join(kRoot, "kind")) != "recording")
    throw InputError(join(kRoot, "kind"), "must be 'recording'");
  if (j.contains("schema_version") && integer(j["schema_version"], join(kRoot, "schema_version")) != 1)
    throw InputError(join(kRoot, "schema_version"), "this build reads version 1");
  RecordingConfig c;
  if (j.contains("camera")) c.camera = camera(j["camera"], join(kRoot, "camera"));
  if (j.contains("depth_scale")) c.depth_scale = positive(j, "depth_scale", kRoot);
  if (j.contains("fps")) c.fps = positive(j, "fps", kRoot);
  if (j.contains("timestamps")) {
    c.timestamps = numbers(j["timestamps"], join(kRoot, "timestamps"));
    check_timestamps(c.timestamps, join(kRoot, "timestamps"));
  }
  if (j.contains("camera_to_base")) {
    const std::string p = join(kRoot, "camera_to_base");
    const Json& t = j["camera_to_base"];
    if (!t.is_object()) throw InputError(p, "must be an object");
    check_keys(t, {"translation", "rotation"}, p);
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    if (t.contains("rotation")) m.linear() = quat_wxyz(t["rotation"], join(p, "rotation")).toRotationMatrix();
    if (t.contains("translation")) m.translation() = vec3(t["translation"], join(p, "translation"));
    c.camera_to_base = m;
  }
  if (j.contains("hand")) c.hand = parse_hand_choice(string(j["hand"], join(kRoot, "hand")), join(kRoot, "hand"));
  if (j.contains("landmarks")) {
    const std::string p = join(kRoot, "landmarks");
    const Json& frames = array(j["landmarks"], p);
    std::vector<std::optional<Landmarks2D>> out;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const std::string pf = index(p, f);
      if (frames[f].is_null()) {
        out.emplace_back();
        continue;
      }
      const Json& pts = array(frames[f], pf, 21);
      Landmarks2D lm;
      for (std::size_t i = 0; i < 21; ++i) {
        const Json& xy = array(pts[i], index(pf, i));
        if (xy.size() < 2 || xy.size() > 3) throw InputError(index(pf, i), "must be [x, y] pixels (optionally z)");
        lm[i] = {number(xy[0], index(index(pf, i), 0)), number(xy[1], index(index(pf, i), 1))};
      }
      out.push_back(lm);
    }
    c.landmarks = std::move(out);
  }
  return c;
}

}  // namespace mimic::recording
