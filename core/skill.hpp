#pragma once
// Skill: everything needed to roll out a learned movement, and nothing that can be derived from
// it (basis centres and widths follow from `bases` and `alpha_s`). Immutable once learned: the
// rollout keeps its scratch state elsewhere (learn/dmp/rollout.hpp), as Pinocchio keeps Data
// beside Model.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/learn_params.hpp"
#include "core/geometry/types.hpp"

namespace mimic {

inline constexpr int kSkillSchemaVersion = 1;

// One change of the gripper state at phase time u = t / tau (0 at the start, 1 at the end).
struct GripEvent {
  double u = 0;
  double value = 0;  // 1 closed, 0 open
};

struct SkillQuality {
  double reproduction_rmse = 0;  // metres, DMP rollout vs the demo as given, at its samples
  double reproduction_max = 0;
  // When learning smoothed the demo first: the position error against the smoothed demo the DMP
  // was fit to.
  std::optional<double> filtered_rmse, filtered_max;
  double orientation_rmse_deg = 0;  // orientation DMP vs the demo as given (0 in replay mode)
};

struct Skill {
  LearnParams params;  // as used; damping resolved
  double tau = 0;      // demo duration, seconds
  std::size_t demo_samples = 0;

  // Position DMP, one row of weights per axis (x, y, z).
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double extent = 0;  // metres: the farthest the demo gets from its start (scaled form)
  Eigen::Matrix<double, 3, Eigen::Dynamic> position_weights;

  // Orientation: the demo's profile (replay mode) and a quaternion DMP (dmp mode), both learned
  // always; with orientation=euler also the modified DMP on the hand's Euler angles
  // (learn/dmp/euler_angles.hpp), with the angles it starts and ends at. Those are stored, not
  // derived from the profile: which of the equivalent angle triples a path takes is the
  // learner's choice, and a stored skill must roll out the same whatever a later build chooses.
  std::vector<double> profile_u;  // phase time of each profile sample, increasing, 0 .. 1
  std::vector<Quat> profile;      // end-effector orientation, hemisphere-continuous
  Quat start_orientation = Quat::Identity();
  Quat goal_orientation = Quat::Identity();
  Eigen::Matrix<double, 3, Eigen::Dynamic> orientation_weights;
  Eigen::Matrix<double, 3, Eigen::Dynamic> euler_weights;  // rows yaw, pitch, roll; euler mode only
  Vec3 euler_start = Vec3::Zero(), euler_goal = Vec3::Zero();  // radians (yaw, pitch, roll); euler mode only

  // Gripper schedule by phase: the state at u = 0, then each change.
  double grip_initial = 0;
  std::vector<GripEvent> grip_events;

  SkillQuality quality;
};

}  // namespace mimic
