#include <gtest/gtest.h>

#include <numbers>

#include "core/error.hpp"
#include "learn/features/demonstration_from.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
// A hand track of the smooth demo, with noise-free features and a gap.
HandTrack track_of_demo() {
  HandTrack t;
  const Demonstration d = fixtures::smooth_demo();
  for (std::size_t i = 0; i < d.size(); ++i) {
    HandSample s;
    s.t = d.t[i];
    s.valid = !(i >= 20 && i < 24);  // 4 frames lost
    s.wrist = d.position[i];
    s.euler = euler_from_quat(d.orientation[i]);  // the fixture's orientation, taken as the hand's
    s.hand = quat_from_euler(s.euler);
    s.thumb_index = d.grip[i] > 0.5 ? 0.03 : 0.14;
    t.samples.push_back(s);
  }
  return t;
}
}  // namespace

TEST(Demonstration, FromTrackFillsGapsSmoothsAndThresholds) {
  LearnParams p;
  GapReport gaps;
  const Demonstration d = demonstration_from_track(track_of_demo(), p, &gaps);
  EXPECT_EQ(gaps.samples_filled, 4u);
  ASSERT_EQ(d.size(), 61u);
  const Demonstration truth = fixtures::smooth_demo();
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d.grip[i], truth.grip[i]) << i;
    EXPECT_LT((d.position[i] - truth.position[i]).norm(), 0.02);  // smoothing a smooth curve
    EXPECT_LT(angular_distance(d.orientation[i], gripper_from_hand(truth.orientation[i])), 0.05);
  }
  const Skill s = learn_skill(d, p);
  EXPECT_LE(s.quality.reproduction_rmse, 0.5e-3);
}

TEST(Demonstration, GraspThresholdComesFromTheParams) {
  LearnParams p;
  p.grasp_threshold = 0.02;  // below every distance in the track: never closes
  const Demonstration d = demonstration_from_track(track_of_demo(), p);
  for (double g : d.grip) EXPECT_EQ(g, 0.0);
}

TEST(Demonstration, AClosureTrackIsLearnedByItsOpeningOrByTheDistanceAFixedThresholdAsksFor) {
  HandTrack t = track_of_demo();
  t.grasp_measure = GraspMeasure::closure;
  const Demonstration truth = fixtures::smooth_demo();
  for (std::size_t i = 0; i < t.samples.size(); ++i) t.samples[i].hand_opening = truth.grip[i] > 0.5 ? 0.6 : 0.9;
  for (HandSample& s : t.samples) s.thumb_index = 0.08;  // a power grasp: the tips barely move
  const Demonstration by_opening = demonstration_from_track(t, {});
  for (std::size_t i = 0; i < by_opening.size(); ++i) EXPECT_EQ(by_opening.grip[i], truth.grip[i]) << i;
  // The paper's 10 cm is a thumb-index distance: read on the track's metric distance, all closed,
  // not on the opening (where 0.10 would never close).
  LearnParams paper;
  paper.grasp_threshold = 0.10;
  for (double g : demonstration_from_track(t, paper).grip) EXPECT_EQ(g, 1.0);
  // A measure the track does not carry is refused, by name.
  LearnParams depth;
  depth.grasp_measure = GraspMeasure::depth;
  try {
    demonstration_from_track(t, depth);
    ADD_FAILURE() << "a closure track learned by depth";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grasp_measure");
  }
}

TEST(Demonstration, ASingleFrameGraspGlitchIsIgnoredButTransitionsStay) {
  HandTrack t = track_of_demo();
  const Demonstration truth = fixtures::smooth_demo();
  std::size_t closed = 0;
  while (truth.grip[closed] < 0.5) ++closed;
  t.samples[closed + 5].thumb_index = 0.14;  // one frame seen open in the middle of the pinch
  t.samples[2].thumb_index = 0.03;           // one frame seen closed before it
  const Demonstration d = demonstration_from_track(t, {});
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d.grip[i], truth.grip[i]) << i;
}

TEST(Demonstration, AlreadySmoothedTracksAreNotFilteredTwice) {
  HandTrack t = track_of_demo();
  for (auto& s : t.samples) s.valid = true;
  t.filter_window = 10;
  const Demonstration d = demonstration_from_track(t, {});
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d.position[i], t.samples[i].wrist);
}

TEST(Demonstration, OrientationFeatureMustMatchTheTrack) {
  LearnParams p;
  p.orientation_feature = OrientationFeature::palm;
  EXPECT_THROW(demonstration_from_track(track_of_demo(), p), InputError);
}

TEST(Demonstration, SmoothingKeepsLinesAndConstantOrientation) {
  Demonstration d;
  for (int i = 0; i < 20; ++i) {
    d.t.push_back(i * 0.1);
    d.position.emplace_back(0.1 * i, -0.05 * i, 0.3);
    d.orientation.push_back(quat_x(0.3));
    d.grip.push_back(i > 10);
  }
  const Demonstration s = smooth_demonstration(d, 10);
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i >= 5 && i + 5 < d.size()) {
      EXPECT_NEAR((s.position[i] - d.position[i]).norm(), 0, 1e-12);
    }
    EXPECT_NEAR(angular_distance(s.orientation[i], d.orientation[i]), 0, 1e-12);
    EXPECT_EQ(s.grip[i], d.grip[i]);
  }
}
