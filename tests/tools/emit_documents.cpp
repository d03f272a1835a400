// Writes one document of each kind the codecs produce into a folder, for the schema test.
#include <fstream>
#include <iostream>

#include "core/json/json_codec.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: emit_documents DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  auto write = [&](const std::string& name, const Json& j) {
    std::ofstream(dir + "/" + name) << j.dump(1) << "\n";
  };
  LearnParams p;
  p.grasp_release_threshold = 0.12;
  write("params.json", to_json(p));
  const Skill replay = learn_skill(fixtures::smooth_demo(), {});
  LearnParams pd;
  pd.orientation = OrientationMode::dmp;
  const Skill dmp = learn_skill(fixtures::smooth_demo(), pd);
  write("skill-replay.json", to_json(replay));
  write("skill-dmp.json", to_json(dmp));
  write("trajectory.json", to_json(rollout(SkillModel(dmp), {})));
  HandTrack track;
  const Demonstration d = fixtures::smooth_demo();
  for (std::size_t i = 0; i < d.size(); ++i) {
    HandSample s;
    s.t = d.t[i];
    s.valid = i % 7 != 3;
    s.interpolated = !s.valid && i % 2 == 0;
    s.wrist = d.position[i];
    s.hand = d.orientation[i];
    s.euler = euler_from_quat(s.hand);
    s.thumb_index = 0.05;
    s.grasp = true;
    if (!s.valid && !s.interpolated) s.gap = GapReason::too_fast;
    if (s.interpolated) s.gap = GapReason::no_depth;
    if (s.valid) {
      s.landmarks.emplace();
      for (int k = 0; k < 21; ++k) (*s.landmarks)[k] = s.wrist + Vec3(0.004 * k, 0.002 * k, -0.001 * k);
      s.landmarks_agreed = 15;
      s.hand_scale = 0.97;
    }
    track.samples.push_back(s);
  }
  track.grasp_measure = GraspMeasure::shape;
  track.grasp_threshold_auto = true;
  track.grasp_threshold = 0.054;
  track.grasp_release_threshold = 0.059;
  write("hand_track.json", to_json(track));
  write("demonstration.json", to_json(fixtures::smooth_demo()));
  HandsResult hands;
  hands.width = 640, hands.height = 480, hands.palm_detector_ran = true;
  HandLandmarks h;
  for (int i = 0; i < kHandLandmarks; ++i) {
    h.image[i] = {0.5 + 0.01 * i, 0.4, -0.01 * i};
    h.world[i] = {0.001 * i, -0.002 * i, 0.0};
  }
  h.label = "Left", h.label_index = 0, h.label_score = 0.97, h.anatomical = "right", h.presence = 0.99;
  hands.hands.push_back(h);
  write("hands.json", to_json(hands));
  return 0;
}
