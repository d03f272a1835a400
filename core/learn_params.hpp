#pragma once
// LearnParams: every knob of learning a skill, with the defaults that work out of the box (the
// paper's where they do; where not, why, in docs/dmp.md, docs/grasp.md, docs/hand-3d.md), and the
// bounds validate() enforces (InputError naming the field).
#include <optional>
#include <string>

namespace mimic {

// Original: Ijspeert 2002, tau v' = K (g - x) - D v + (g - x0) f(s). Scales the demo's shape
// per axis by (g - x0); degenerate when an axis barely moves.
// Modified: Pastor 2009, tau v' = K (g - x) - D v - K (g - x0) s + K f(s) (the paper's intent;
// its print "- (g - x0) x" has no fixed point at g). Arrives late for a new goal.
// Scaled (default): tau v' = K (g - x) - D v + T f(s) + r h(u), T rotating and scaling the demo's
// start->goal vector onto the new one (Koutras & Doulgeri 2020), r h(u) a minimum-jerk blend of
// what T cannot map (a loop-shaped demo). Arrives at tau; docs/dmp.md.
enum class Formulation { original, modified, scaled };
// position (default): ridge least squares on the positions the rollout reaches (no second
// derivatives of a noisy demo); ridge: batch ridge on the forcing targets from the demo's
// derivatives; lwr: the paper's locally weighted regression of the same targets.
enum class Regression { position, ridge, lwr };
enum class Integrator { rk4, euler };
// replay: the demo's orientation profile indexed by phase (the paper's experiment); dmp: a
// quaternion DMP (Ude 2014) that reaches a requested goal orientation; euler: the paper's
// conclusion, its modified DMP on the hand's yaw, pitch and roll (learn/dmp/euler_angles.hpp).
enum class OrientationMode { replay, dmp, euler };
// demo (default, the paper's): the demo's orientation as it was, whatever the path's turn;
// heading: turned with the path's heading, R's turn about the vertical (a scene on a level table
// is the same scene turned so; the demo's tilt against gravity kept); path: by the whole rotation
// R of the scaled form's T (the demo moved as a rigid whole). docs/dmp.md.
enum class OrientationFollows { path, heading, demo };
// hand (default): near where the gripper closes or opens the path turns as the hand does, so the
// hand comes to the object as it did in the demo (learn/dmp/grip_approach.hpp); path: the scaled
// path throughout (Koutras & Doulgeri's; skills learned before the choice existed). docs/dmp.md#grip-approach.
enum class GripApproach { hand, path };
// paper: yaw/pitch/roll from thumb tip, index tip and wrist (paper eq. 6, with atan2): degenerate
// in a pinch, where thumb and index tips meet (docs/hand-3d.md);
// palm (default): the frame of the palm plane through wrist, index MCP and pinky MCP.
enum class OrientationFeature { paper, palm };
// closure (default): the whole hand's closure, the four fingers' mean joint flexion in MediaPipe's
// metric hand, read as an opening 1 - flexion / 90 deg (a pinch and a power grasp both read;
// docs/grasp.md); shape: thumb tip to index tip in MediaPipe's metric hand shape (metres,
// depth-independent); depth: between the two tips lifted by the depth image at their pixels (the
// paper's).
enum class GraspMeasure { closure, shape, depth };

struct LearnParams {
  int bases = 30;
  double stiffness = 156.25;       // K (a_z b_z with a_z = 25, b_z = a_z / 4)
  std::optional<double> damping;   // D; unset: critically damped, 2 sqrt(K)
  double alpha_s = 4.605170185988091;  // phase decay: s(tau) = 0.01
  Formulation formulation = Formulation::scaled;
  Regression regression = Regression::position;
  double ridge_lambda = 1e-9;
  Integrator integrator = Integrator::rk4;
  // The mean filter's window in samples (1: off). Unset: for hand tracks (camera noise) the
  // paper's k = 10 frames at its 30 fps, that is a third of a second in the track's own frames
  // (3 at 10 Hz, 20 at 60 Hz); none for trajectories (CSV, JSON), which are learned as given.
  std::optional<int> filter_window;
  // In the grasp measure's unit (metres for shape and depth, the opening for closure); closed when
  // the measure is below. Unset ("auto"): the split between this demonstration's open and closed
  // levels, with hysteresis (docs/grasp.md).
  std::optional<double> grasp_threshold;
  std::optional<double> grasp_release_threshold;  // with a fixed threshold: reopen only above this
  // Unset: closure; with a fixed grasp_threshold, shape (a number is the paper's thumb-index
  // distance in metres).
  std::optional<GraspMeasure> grasp_measure;
  double grasp_dwell = 0.3;        // seconds: a close or release held for less is ignored
  double max_hand_speed = 3.0;     // m/s: a frame whose wrist would move faster is a gap
  // rad/s: a frame whose hand would turn faster is an orientation gap (docs/hand-3d.md: the
  // forearm's whole turn, about 180 deg, as fast as a person turns a hand that carries something).
  double max_hand_angular_speed = 10.0;
  OrientationMode orientation = OrientationMode::replay;
  OrientationFollows orientation_follows = OrientationFollows::demo;
  GripApproach grip_approach = GripApproach::hand;
  // Unset: palm when extracting; when learning from a track, the feature it was extracted with.
  std::optional<OrientationFeature> orientation_feature;
  double max_gap = 0.5;            // seconds: longest gap in a track that is interpolated

  static constexpr double kTrackFilterSeconds = 1.0 / 3;  // the paper's k = 10 at 30 fps
  static constexpr OrientationFeature kDefaultOrientationFeature = OrientationFeature::palm;

  double damping_or_default() const;
  GraspMeasure grasp_measure_or_default() const;
  // `frame_period`: the track's, in seconds (frame_period(track)).
  int track_filter_window(double frame_period) const;
  int trajectory_filter_window() const { return filter_window.value_or(1); }
  // Throws InputError naming the first field out of bounds.
  void validate() const;
};

// The mean filter's window for a hand track left unset: kTrackFilterSeconds in frames of
// `frame_period` seconds, at least 1 (1 also when the period is unknown).
int default_track_filter_window(double frame_period);

// True for the name of a LearnParams field as it appears in JSON ("bases", "alpha_s", ...).
bool is_learn_param(const std::string& key);

const char* to_string(Formulation v);
const char* to_string(Regression v);
const char* to_string(Integrator v);
const char* to_string(OrientationMode v);
const char* to_string(OrientationFollows v);
const char* to_string(GripApproach v);
const char* to_string(OrientationFeature v);
const char* to_string(GraspMeasure v);
// Each parse_* throws InputError(field, "must be one of ...") on an unknown name.
Formulation parse_formulation(const std::string& s, const std::string& field = "formulation");
Regression parse_regression(const std::string& s, const std::string& field = "regression");
Integrator parse_integrator(const std::string& s, const std::string& field = "integrator");
OrientationMode parse_orientation_mode(const std::string& s, const std::string& field = "orientation");
OrientationFollows parse_orientation_follows(const std::string& s, const std::string& field = "orientation_follows");
GripApproach parse_grip_approach(const std::string& s, const std::string& field = "grip_approach");
OrientationFeature parse_orientation_feature(const std::string& s,
                                             const std::string& field = "orientation_feature");
GraspMeasure parse_grasp_measure(const std::string& s, const std::string& field = "grasp_measure");

}  // namespace mimic
