#include "learn/synth/synth_writer.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/synth/renderer.hpp"

namespace mimic::synth {
namespace fs = std::filesystem;
namespace {

PinholeCamera synth_camera() {
  PinholeCamera c;
  c.fx = c.fy = 465.7, c.cx = 320, c.cy = 240, c.width = 640, c.height = 480;
  return c;
}

Eigen::Isometry3d synth_camera_to_base() {
  // Camera x right = base x, camera y down = base -y, camera z forward = base -z.
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  m.translation() = Eigen::Vector3d(0.45, 0, 1.0);
  return m;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void pack(const fs::path& folder, const std::string& out) {
  archive* a = archive_write_new();
  if (out.ends_with(".zip")) {
    archive_write_set_format_zip(a);
  } else {
    archive_write_set_format_pax_restricted(a);
    archive_write_add_filter_gzip(a);
  }
  if (archive_write_open_filename(a, out.c_str()) != ARCHIVE_OK) {
    archive_write_free(a);
    throw InputError("output", out + ": cannot write");
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<char> buf;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    buf.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, fs::relative(f, folder).string().c_str());
    archive_entry_set_size(e, static_cast<la_int64_t>(buf.size()));
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_perm(e, 0644);
    archive_write_header(a, e);
    archive_write_data(a, buf.data(), buf.size());
    archive_entry_free(e);
  }
  archive_write_close(a);
  archive_write_free(a);
}

}  // namespace

std::size_t write_synth_recording(const std::vector<ScriptFrame>& frames, const SynthOptions& o, const std::string& out,
                                  const std::vector<std::vector<SceneBox>>& objects) {
  const bool packed = out.ends_with(".zip") || out.ends_with(".tar.gz");
  const fs::path folder = packed ? fs::path(out + ".parts") : fs::path(out);
  if (fs::exists(folder)) throw InputError("output", folder.string() + " exists already");
  const bool tum = o.layout == "tum", raw = o.layout == "raw";
  if (!tum && !raw && o.layout != "open3d") throw InputError("--layout", "must be open3d, tum or raw");
  fs::create_directories(folder / (tum ? "rgb" : "color"));
  fs::create_directories(folder / "depth");
  const auto camera = synth_camera();
  const auto camera_to_base = synth_camera_to_base();
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> unit(0, 1);
  std::uniform_real_distribution<double> share(0, 1);
  nlohmann::json truth = nlohmann::json::array();
  std::ofstream csv(folder / "trajectory.csv"), rgb_list, depth_list;
  csv << "t,x,y,z,qw,qx,qy,qz,grip\n";
  if (tum) {
    rgb_list.open(folder / "rgb.txt");
    depth_list.open(folder / "depth.txt");
    rgb_list << "# color images\n# synthesized by mimic synth\n# timestamp filename\n";
    depth_list << "# depth maps\n# synthesized by mimic synth\n# timestamp filename\n";
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    HandPose pose = frames[i].pose;
    if (o.tremor_mm > 0)
      pose.wrist.translation() += Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * o.tremor_mm / 1000;
    const auto g = pose_geometry(pose);
    auto frame = render(g, camera, camera_to_base, o.threads, i < objects.size() ? objects[i] : std::vector<SceneBox>{});
    // The camera-visible wrist: its pixel back-projected with the rendered (noise-free) depth.
    const Eigen::Vector3d wc = camera_to_base.inverse() * g.landmarks[0];
    const double u = camera.fx * wc.x() / wc.z() + camera.cx, v = camera.fy * wc.y() / wc.z() + camera.cy;
    nlohmann::json visible = nullptr;
    if (u >= 0 && v >= 0 && u < camera.width && v < camera.height) {
      const double d = frame.depth.data[static_cast<std::size_t>(v) * camera.width + static_cast<std::size_t>(u)] / 1000.0;
      visible = vec(camera_to_base * Eigen::Vector3d((u - camera.cx) / camera.fx * d, (v - camera.cy) / camera.fy * d, d));
    }
    for (auto& z : frame.depth.data) {
      if (o.hole_share > 0 && share(rng) < o.hole_share) {
        z = 0;
      } else if (o.depth_noise_mm > 0 && z) {
        const double m = z / 1000.0;
        z = static_cast<std::uint16_t>(std::clamp(std::lround(z + unit(rng) * o.depth_noise_mm * m * m), 0L, 65535L));
      }
    }
    const double thumb_index = (g.landmarks[4] - g.landmarks[8]).norm();
    const bool grasp = frames[i].grasp();
    const Eigen::Quaterniond q(pose.wrist.linear());
    nlohmann::json lm = nlohmann::json::array();
    for (const auto& p : g.landmarks) lm.push_back(vec(p));
    truth.push_back({{"t", frames[i].t}, {"wrist", vec(g.landmarks[0])}, {"visible_wrist", visible},
                     {"hand", {q.w(), q.x(), q.y(), q.z()}}, {"landmarks", lm}, {"thumb_index", thumb_index},
                     {"grasp", grasp}, {"closure", frames[i].closure}});
    // A trajectory demo is in end-effector terms: the paper's gripper frame q_hand q_y(pi/2), as a
    // hand track's `gripper` (what a robot executes; a flat hand gives a gripper pointing down).
    const Quat gq = gripper_from_hand(q);
    csv << frames[i].t << "," << g.landmarks[0].x() << "," << g.landmarks[0].y() << "," << g.landmarks[0].z() << ","
        << gq.w() << "," << gq.x() << "," << gq.y() << "," << gq.z() << "," << (grasp ? 1 : 0) << "\n";
    cv::Mat rgb(frame.color.height, frame.color.width, CV_8UC3, frame.color.pixels.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    const cv::Mat depth(frame.depth.height, frame.depth.width, CV_16UC1, frame.depth.data.data());
    char name[40];
    if (raw) {
      // Plain pixels for other writers (the tests' .bag writer): RGB bytes, little-endian depth.
      std::snprintf(name, sizeof name, "%06zu", i);
      std::ofstream(folder / "color" / (std::string(name) + ".rgb"), std::ios::binary)
          .write(reinterpret_cast<const char*>(frame.color.pixels.data()), static_cast<std::streamsize>(frame.color.pixels.size()));
      std::ofstream(folder / "depth" / (std::string(name) + ".u16"), std::ios::binary)
          .write(reinterpret_cast<const char*>(frame.depth.data.data()), static_cast<std::streamsize>(frame.depth.data.size() * 2));
    } else if (tum) {
      std::snprintf(name, sizeof name, "%.6f.png", 1700000000.0 + frames[i].t);
      cv::imwrite((folder / "rgb" / name).string(), bgr);
      cv::imwrite((folder / "depth" / name).string(), depth);
      rgb_list << std::fixed << 1700000000.0 + frames[i].t << " rgb/" << name << "\n";
      depth_list << std::fixed << 1700000000.0 + frames[i].t << " depth/" << name << "\n";
    } else {
      std::snprintf(name, sizeof name, "%06zu.png", i);
      cv::imwrite((folder / "color" / name).string(), bgr);
      cv::imwrite((folder / "depth" / name).string(), depth);
    }
  }
  csv.close(), rgb_list.close(), depth_list.close();  // complete on disk before packing
  if (raw)
    std::ofstream(folder / "camera.json") << nlohmann::json{{"fx", 465.7}, {"fy", 465.7}, {"cx", 320}, {"cy", 240},
                                                            {"width", 640}, {"height", 480}, {"baseline", 0.0}, {"fps", o.fps}}.dump(1);
  if (!tum && !raw)
    std::ofstream(folder / "intrinsic.json") << nlohmann::json{{"width", 640}, {"height", 480},
                                                                {"intrinsic_matrix", {465.7, 0, 0, 0, 465.7, 0, 320, 240, 1}},
                                                                {"depth_scale", 1000.0}, {"fps", o.fps}}.dump(1);
  const Eigen::Quaterniond cq(camera_to_base.linear());
  nlohmann::json config = {{"kind", "recording"}, {"schema_version", 1},
                           {"camera", {{"model", "pinhole"}, {"fx", 465.7}, {"fy", 465.7}, {"cx", 320}, {"cy", 240}, {"width", 640}, {"height", 480}}},
                           {"depth_scale", 1000.0},
                           {"camera_to_base", {{"translation", vec(camera_to_base.translation())}, {"rotation", {cq.w(), cq.x(), cq.y(), cq.z()}}}},
                           {"hand", "right"}};
  if (!tum) config["fps"] = o.fps;
  std::ofstream(folder / "mimic.json") << config.dump(1);
  std::ofstream(folder / "ground_truth.json") << nlohmann::json{{"kind", "synth_ground_truth"}, {"fps", o.fps}, {"frames", truth}}.dump();
  if (!fs::exists(folder / "ground_truth.json")) throw InputError("output", "cannot write into " + folder.string());
  if (packed) {
    pack(folder, out);
    fs::remove_all(folder);
  }
  return frames.size();
}

}  // namespace mimic::synth
