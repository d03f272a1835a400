// mimic hands IMAGE... [--max-hands N] [--overlay DIR] [--video] [-o FILE]
// Runs MediaPipe Hands (in-process) on images and prints the hands found as JSON, in the
// official solution's fields; --overlay also writes each image with its landmarks drawn.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "client/commands/commands.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "learn/hands/hand_landmarker.hpp"
#include "learn/imageio/image_file.hpp"

namespace mimic::cli {
namespace {

struct HandsOptions {
  std::vector<std::string> images;
  std::string output, overlay_dir, models_dir;
  int max_hands = 2;
  int model_complexity = 1;
  double min_detection = 0.5, min_presence = 0.5;
  int threads = 1;
  bool video = false;
};

std::string overlay_path(const std::string& dir, const std::string& image, std::set<std::string>& used) {
  const std::string stem = std::filesystem::path(image).stem().string();
  std::string name = stem + ".png";
  for (int k = 2; used.count(name); ++k) name = stem + "-" + std::to_string(k) + ".png";
  used.insert(name);
  return (std::filesystem::path(dir) / name).string();
}

void run(const HandsOptions& o) {
  if (o.max_hands < 1) throw InputError("--max-hands", "must be at least 1");
  if (o.model_complexity != 0 && o.model_complexity != 1) throw InputError("--model-complexity", "must be 0 (lite) or 1 (full)");
  if (!(o.min_detection >= 0 && o.min_detection <= 1)) throw InputError("--min-detection-confidence", "must be in [0, 1]");
  if (!(o.min_presence >= 0 && o.min_presence <= 1)) throw InputError("--min-presence-confidence", "must be in [0, 1]");
  if (o.threads < 1) throw InputError("--threads", "must be at least 1");
  if (!o.overlay_dir.empty() && !std::filesystem::is_directory(o.overlay_dir))
    throw InputError("--overlay", o.overlay_dir + ": not a directory");
  // Every image is decoded before any work, so that a bad file fails the command up front.
  std::vector<RgbImage> images;
  for (const auto& path : o.images) images.push_back(hands::read_image(path));

  const auto complexity = o.model_complexity == 0 ? hands::ModelComplexity::lite : hands::ModelComplexity::full;
  hands::HandLandmarkerOptions options;
  options.max_hands = o.max_hands;
  options.min_detection_confidence = o.min_detection;
  options.min_presence_confidence = o.min_presence;
  options.threads = o.threads;
  hands::HandLandmarker landmarker(hands::HandModels::load(o.models_dir, complexity), options);

  Json out_images = Json::array();
  std::set<std::string> used;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto result = o.video ? landmarker.track(images[i].view()) : landmarker.detect(images[i].view());
    Json j = to_json(result);
    j["image"] = o.images[i];
    out_images.push_back(std::move(j));
    if (!o.overlay_dir.empty()) hands::write_overlay(overlay_path(o.overlay_dir, o.images[i], used), images[i], result);
  }
  const Json doc = {{"kind", "hands_run"},
                    {"schema_version", 1},
                    {"options",
                     {{"max_hands", o.max_hands},
                      {"model_complexity", o.model_complexity},
                      {"min_detection_confidence", o.min_detection},
                      {"min_presence_confidence", o.min_presence},
                      {"mode", o.video ? "video" : "static"}}},
                    {"images", out_images}};
  if (o.output.empty()) std::cout << doc.dump(1) << "\n";
  else write_file_atomically(o.output, doc.dump(1) + "\n");
}

}  // namespace

void add_hands(CLI::App& app) {
  auto o = std::make_shared<HandsOptions>();
  o->models_dir = hands::default_models_dir();
  CLI::App* cmd = app.add_subcommand("hands", "Find hands in images with MediaPipe Hands (JSON landmarks, overlays)");
  cmd->add_option("images", o->images, "Image files (JPEG, PNG, ...)")->required();
  cmd->add_option("--max-hands", o->max_hands, "Most hands per image")->capture_default_str();
  cmd->add_option("--overlay", o->overlay_dir, "Folder to write each image with its landmarks drawn (PNG)");
  cmd->add_option("-o,--output", o->output, "Write the JSON here instead of stdout");
  cmd->add_option("--models-dir", o->models_dir, "MediaPipe Hands models (MIMIC_MODELS_DIR)")->capture_default_str();
  cmd->add_option("--model-complexity", o->model_complexity, "0: lite models, 1: full models")->capture_default_str();
  cmd->add_option("--min-detection-confidence", o->min_detection, "Palm detector score threshold")->capture_default_str();
  cmd->add_option("--min-presence-confidence", o->min_presence, "Hand presence threshold")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads per model")->capture_default_str();
  cmd->add_flag("--video", o->video, "Treat the images as consecutive video frames (tracking mode)");
  cmd->callback([o] { run(*o); });
}

}  // namespace mimic::cli
