// 03: from an RGB-D recording to a hand track in the robot's base frame.
//
//   03_extract_track models/ ../shared/testdata/real/hrt1-pick-place/task_1
//
// A recording (a folder or an archive of colour + depth frames, with mimic.json giving the
// camera) is read one frame at a time. Each frame: hand landmarks, fitted to the depth, give a
// 3D wrist, orientation and grasp. Over the whole track: implausible frames become gaps, short
// gaps are filled, and a mean filter smooths it. The report says how much of that happened.
#include <cstdio>
#include <filesystem>

#include "learn/extraction/extraction.hpp"
#include "learn/recording/open_recording.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MODELS_DIR RECORDING\n", argv[0]);
    return 2;
  }
  // Archives are unpacked under the scratch folder (and removed with the source); a folder is
  // read in place.
  const auto source = mimic::recording::open_recording(argv[2], std::filesystem::temp_directory_path());
  std::printf("%s recording, %zu frames\n", source->info().layout.c_str(), source->info().frames);

  // Null when the recording gives its own landmarks; otherwise a landmarker in tracking mode.
  const auto models = mimic::hands::HandModels::load(argv[1], mimic::hands::ModelComplexity::full);
  const auto landmarker = mimic::make_landmarker(*source, models);

  // Default options: the palm orientation (its rigid palm fitted through the camera), the grasp
  // from the whole hand's closure, a mean filter of a third of a second in this recording's frames.
  const mimic::ExtractionResult r = mimic::extract_hand_track(*source, landmarker.get(), mimic::ExtractionOptions{});
  const mimic::QualityReport& q = r.report;

  std::printf("hand in %zu/%zu frames, with depth in %zu, kept %zu (too fast %zu, not hand-shaped %zu)\n",
              q.frames_with_hand, q.frames_total, q.frames_with_depth, q.frames_kept, q.rejected_too_fast,
              q.rejected_not_hand_shaped);
  std::printf("landmarks agreeing with depth: mean %.1f of 21, min %d; longest gap %.2f s\n",
              q.landmarks_agreed_mean, q.landmarks_agreed_min, q.longest_gap);
  std::printf("wrist jitter %.1f mm raw, %.1f mm filtered; grasp (%s) closes %zu time(s)\n", q.jitter_raw_mm,
              q.jitter_filtered_mm, q.grasp_measure.c_str(), q.grasp_closes);
  std::printf("hand turns between frames: median %.1f deg raw, %.1f filtered; at most %.1f raw, %.1f filtered\n",
              q.turn_raw_deg.median, q.turn_filtered_deg.median, q.turn_raw_deg.max, q.turn_filtered_deg.max);
  const mimic::HandSample& first = r.track.samples.front();
  std::printf("track: %zu samples over %.2f s, wrist starts at (%.3f, %.3f, %.3f) m in the base frame\n",
              r.track.samples.size(), q.duration, first.wrist.x(), first.wrist.y(), first.wrist.z());
  return 0;
}
