#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"

using namespace mimic;

TEST(LearnParams, DefaultsFollowThePaperOrSayWhyNot) {
  const LearnParams p;
  EXPECT_FALSE(p.filter_window.has_value());  // a third of a second for a raw hand track, off for a trajectory
  EXPECT_EQ(p.track_filter_window(1.0 / 30), 10);  // the paper's k at its 30 fps
  EXPECT_EQ(p.trajectory_filter_window(), 1);
  EXPECT_FALSE(p.orientation_feature.has_value());  // palm when extracting, the track's when learning
  EXPECT_EQ(p.regression, Regression::position);
  EXPECT_FALSE(p.grasp_threshold.has_value());  // auto: real open hands read under the paper's 0.10 m
  // The whole hand's closure, a pinch and a power grasp alike; a fixed threshold (a number of
  // metres, the paper's rule) reads the thumb-index distance in the metric hand.
  EXPECT_EQ(p.grasp_measure_or_default(), GraspMeasure::closure);
  LearnParams fixed;
  fixed.grasp_threshold = 0.10;
  EXPECT_EQ(fixed.grasp_measure_or_default(), GraspMeasure::shape);
  fixed.grasp_measure = GraspMeasure::closure;
  EXPECT_EQ(fixed.grasp_measure_or_default(), GraspMeasure::closure);
  EXPECT_DOUBLE_EQ(p.max_hand_angular_speed, 10.0);  // docs/hand-3d.md: the forearm's turn as fast as a person turns a hand
  EXPECT_DOUBLE_EQ(p.grasp_dwell, 0.3);
  EXPECT_DOUBLE_EQ(p.max_hand_speed, 3.0);
  EXPECT_EQ(p.formulation, Formulation::scaled);
  EXPECT_EQ(p.orientation, OrientationMode::replay);
  EXPECT_DOUBLE_EQ(p.damping_or_default(), 25.0);  // critically damped: 2 sqrt(156.25)
  EXPECT_NO_THROW(p.validate());
}

TEST(LearnParams, TrackFilterWindowIsAThirdOfASecondInTheTracksFrames) {
  const LearnParams p;
  EXPECT_EQ(p.track_filter_window(0.1), 3);     // a 10 Hz robot head camera
  EXPECT_EQ(p.track_filter_window(1.0 / 6), 2);  // a D435 at 6 fps
  EXPECT_EQ(p.track_filter_window(1.0 / 60), 20);
  EXPECT_EQ(p.track_filter_window(1.0), 1);  // 1 fps: nothing to average
  EXPECT_EQ(p.track_filter_window(0), 1);    // a single sample: no period
  EXPECT_EQ(p.track_filter_window(1e-6), 301);  // capped where validate() caps an explicit window
  LearnParams q;
  q.filter_window = 7;
  EXPECT_EQ(q.track_filter_window(0.1), 7);  // an explicit window is frames, whatever the rate
  HandTrack track;
  for (double t : {0.0, 0.1, 0.2, 0.35, 0.45, 0.55}) {
    track.samples.emplace_back();
    track.samples.back().t = t;
  }
  EXPECT_NEAR(frame_period(track), 0.1, 1e-12);  // the median spacing: one late frame does not count
  EXPECT_EQ(frame_period(HandTrack{}), 0);
}

TEST(LearnParams, BoundsNameTheField) {
  auto field_of = [](auto mutate) {
    LearnParams p;
    mutate(p);
    try {
      p.validate();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of([](LearnParams& p) { p.bases = 1; }), "bases");
  EXPECT_EQ(field_of([](LearnParams& p) { p.bases = 501; }), "bases");
  EXPECT_EQ(field_of([](LearnParams& p) { p.stiffness = 0; }), "stiffness");
  EXPECT_EQ(field_of([](LearnParams& p) { p.stiffness = std::nan(""); }), "stiffness");
  EXPECT_EQ(field_of([](LearnParams& p) { p.damping = -1; }), "damping");
  EXPECT_EQ(field_of([](LearnParams& p) { p.alpha_s = 0; }), "alpha_s");
  EXPECT_EQ(field_of([](LearnParams& p) { p.filter_window = 0; }), "filter_window");
  EXPECT_EQ(field_of([](LearnParams& p) { p.grasp_threshold = 5; }), "grasp_threshold");
  EXPECT_EQ(field_of([](LearnParams& p) { p.grasp_threshold = 0.1, p.grasp_release_threshold = 0.05; }),
            "grasp_release_threshold");
  EXPECT_EQ(field_of([](LearnParams& p) { p.grasp_release_threshold = 0.12; }), "grasp_release_threshold");
  EXPECT_EQ(field_of([](LearnParams& p) { p.grasp_dwell = -0.1; }), "grasp_dwell");
  EXPECT_EQ(field_of([](LearnParams& p) { p.max_hand_speed = 0; }), "max_hand_speed");
  EXPECT_EQ(field_of([](LearnParams& p) { p.max_hand_angular_speed = 0; }), "max_hand_angular_speed");
  EXPECT_EQ(field_of([](LearnParams& p) { p.max_gap = -1; }), "max_gap");
}

TEST(LearnParams, JsonOverridesValidatesAndRejectsUnknownKeys) {
  const LearnParams p = learn_params_from_json(
      Json{{"bases", 12}, {"formulation", "original"}, {"orientation", "dmp"}, {"damping", 30.0}});
  EXPECT_EQ(p.bases, 12);
  EXPECT_EQ(p.formulation, Formulation::original);
  EXPECT_EQ(p.orientation, OrientationMode::dmp);
  EXPECT_DOUBLE_EQ(p.damping_or_default(), 30.0);
  auto field_of = [](const Json& j) {
    try {
      learn_params_from_json(j);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of(Json{{"bases", 1}}), "params.bases");
  EXPECT_EQ(field_of(Json{{"bases", 2.5}}), "params.bases");
  EXPECT_EQ(field_of(Json{{"formulation", "pastor"}}), "params.formulation");
  EXPECT_EQ(field_of(Json{{"bogus", 1}}), "params.bogus");
  EXPECT_EQ(field_of(Json{{"stiffness", "high"}}), "params.stiffness");
  EXPECT_EQ(field_of(Json{{"grasp_threshold", "half"}}), "params.grasp_threshold");
  EXPECT_EQ(field_of(Json{{"grasp_measure", "tips"}}), "params.grasp_measure");
  EXPECT_FALSE(learn_params_from_json(Json{{"grasp_threshold", "auto"}}).grasp_threshold);
  EXPECT_DOUBLE_EQ(*learn_params_from_json(Json{{"grasp_threshold", 0.07}}).grasp_threshold, 0.07);
}

TEST(LearnParams, JsonRoundTrip) {
  LearnParams p;
  p.bases = 17;
  p.regression = Regression::lwr;
  p.integrator = Integrator::euler;
  p.grasp_threshold = 0.08;
  p.grasp_release_threshold = 0.12;
  p.grasp_measure = GraspMeasure::depth;
  p.grasp_dwell = 0.5;
  p.orientation_feature = OrientationFeature::palm;
  const LearnParams back = learn_params_from_json(to_json(p));
  EXPECT_EQ(to_json(back), to_json(p));
  EXPECT_EQ(to_json(learn_params_from_json(to_json(LearnParams{}))), to_json(LearnParams{}));
}
