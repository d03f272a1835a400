#pragma once
// Rolling a skill out for a new start and goal.
//
// Rollout is the scratch state (Pinocchio's Data beside the immutable SkillModel): reset() checks
// a request and may allocate nothing; next() integrates up to the next output sample and
// allocates nothing (a test counts allocations). Integration runs in sub-steps of at most
// max_substep whatever the output spacing dt: RK4 (default) or explicit Euler for the position;
// velocity Verlet on the rotation group (exp map, second order) for the quaternion DMP, which
// keeps the quaternion unit-length by construction; the Euler-angle DMP (orientation=euler) as
// the position.
// Time semantics: tau is the duration (the demo's by default); output samples are at t = k dt.
// After tau the rollout continues, while the position is farther than goal_tolerance from the
// goal, for at most max_overtime * tau (continue_past_tau = false stops at tau); the trajectory
// reports the distance left.
#include <optional>
#include <span>

#include "core/trajectory.hpp"
#include "learn/dmp/coupling.hpp"
#include "learn/dmp/skill_model.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "learn/dmp/step_map.hpp"

namespace mimic {

struct RolloutRequest {
  // Metres: a start or goal coordinate beyond this is refused (a typo in units, not a workspace).
  static constexpr double kMaxCoordinate = 10.0;
  std::optional<Vec3> start;  // default: the demo's start
  std::optional<Vec3> goal;   // default: the demo's goal
  // m/s at t = 0 (default at rest): replanning from a moving state, as ROS dmp's x_dot_0.
  static constexpr double kMaxStartSpeed = 10.0;
  std::optional<Vec3> start_velocity;
  // replay: the demo's profile turned to start here; dmp, euler: the orientation DMP starts here
  // (and, with no goal_orientation, its goal turns with it). None: the demo's start orientation,
  // turned as the skill's orientation_follows says (docs/dmp.md#scaled-exactly). Near the grips
  // the path turns as the hand does (docs/dmp.md#grip-approach).
  std::optional<Quat> start_orientation;
  std::optional<Quat> goal_orientation;   // only with orientation=dmp or euler
  std::optional<double> duration;         // tau in seconds; default: the demo's duration
  double dt = 0.01;
  // Seconds into the movement where this rollout begins (ROS dmp's t_0): the phase, the forcing
  // and the gripper schedule start there, from `start` and `start_velocity` (the robot's state
  // then); sample times run from start_time. In [0, duration).
  double start_time = 0;
  // Seconds of output from start_time (ROS dmp's seg_length); none: to the end.
  std::optional<double> segment;
  // At tau the rollout stops if within goal_tolerance of the goal; otherwise it settles for at
  // most max_overtime * tau more (a robot has no use for seconds of sub-millimetre creeping).
  double goal_tolerance = 1e-3;  // metres
  bool continue_past_tau = true;
  double max_overtime = 0.1;  // in units of tau
  // Seconds: the integration step never exceeds this (or dt). At 10 ms the rollout differs from
  // a 0.1 ms one by under 1e-7 m and 1e-4 rad (a test holds it to that).
  double max_substep = 1e-2;
  std::size_t max_samples = 100000;
  // A coupling term added while integrating (learn/dmp/coupling.hpp), not owned: it must outlive
  // the rollout. None: the plain DMP.
  const Coupling* coupling = nullptr;
};

class Rollout {
 public:
  explicit Rollout(const SkillModel& model) : model_(&model) {}
  // Throws InputError naming the request field at fault.
  void reset(const RolloutRequest& request);
  bool done() const { return done_; }
  // The next output sample (the first call gives t = 0).
  const TrajectorySample& next();
  // The same, written into `out` (no copy of a sample).
  void next_into(TrajectorySample& out);
  // Upper bound of the samples this request produces (to preallocate).
  std::size_t capacity() const { return capacity_; }
  double distance_to_goal() const { return (x_.head<3>() - goal_).norm(); }
  // After reset(): a served position at phase time u taken back onto the plain scaled path, the
  // turn near the grips undone (learn/dmp/grip_approach.hpp); the identity away from them.
  Vec3 plain_position(const Vec3& served, double u) const;

 private:
  // tau v' = K (g - x) - D v + c(t): c(t), the part that does not depend on the state.
  Eigen::Vector4d drive(double u, double s, const Forcing& f) const;
  Vec3 euler_drive(double s, const Forcing& f) const;
  Vec3 orientation_spring(const Forcing& f) const;
  template <OrientationMode Mode>
  void substep();
  void emit(TrajectorySample& out);
  void approach_grip_as_hand(double u, TrajectorySample& out) const;
  const GripNeighbourhood* grip_neighbourhood_at(double u) const;  // null: none, or no turn
  Vec3 grip_point(const GripNeighbourhood& n) const;

  const SkillModel* model_;
  RolloutRequest request_;
  Formulation form_ = Formulation::scaled;
  bool rk4_ = true, dmp_orientation_ = false, euler_orientation_ = false, done_ = true;
  double tau_ = 1, h_ = 1e-3, K_ = 0, D_ = 0, decay_h_ = 1, decay_half_ = 1;
  double inv_tau_ = 1, h_over_tau_ = 1e-3, verlet_damping_ = 1;  // divisions hoisted out of the step
  int substeps_ = 1;
  void (Rollout::*substep_)() = &Rollout::substep<OrientationMode::replay>;  // for the skill's mode
  std::size_t emitted_ = 0, on_time_ = 0, capacity_ = 0;
  // The position's vectors padded with a zero fourth lane: one AVX register each, so a step's
  // linear algebra is whole-register arithmetic instead of pairs and singles.
  using Padded = Eigen::Vector4d;
  Vec3 start_, goal_;
  Padded K_goal_, scale_;  // scale_: (g - x0) (original) or K (g - x0) (modified)
  Eigen::Matrix4d transform_ = Eigen::Matrix4d::Identity();  // scaled: T and r (learn/dmp/spatial_scaling.hpp)
  Padded residual_ = Padded::Zero();
  // theta k, W R^T: the turn of the path near the grips (learn/dmp/grip_approach.hpp); zero: none.
  Vec3 grip_turn_ = Vec3::Zero();
  StepMap map_;  // one sub-step of the chosen integrator on the linear part
  Quat offset_ = Quat::Identity(), q_goal_ = Quat::Identity();  // q_goal_ in frame_
  Quat frame_ = Quat::Identity();  // the orientation DMPs' output turned by this (reset())
  Vec3 euler_start_ = Vec3::Zero(), euler_goal_ = Vec3::Zero(), euler_scale_ = Vec3::Zero();
  // State.
  double t_ = 0, s_ = 1;
  Padded x_, v_;
  Vec3 eta_;
  // Orientation DMP: the error g q*, the rotation of the next half step, and the coefficients
  // of its recurrence (substep()).
  Quat q_error_ = Quat::Identity();
  Vec3 half_step_ = Vec3::Zero();
  double half_step_decay_ = 1, half_step_gain_ = 0, eta_from_half_step_ = 0, eta_from_spring_ = 0;
  Vec3 euler_ = Vec3::Zero(), euler_tau_rate_ = Vec3::Zero();  // Euler angles, tau times their rates
  Forcing f_now_{};
  Padded c_now_ = Padded::Zero();  // drive(s_, f_now_), shared by the next step and the output
  Padded coupling_now_ = Padded::Zero();  // the coupling term at the last sub-step's start
  bool coupling_started_ = false;
  Quat last_orientation_ = Quat::Identity();  // the last emitted sample's, for the coupling
  Vec3 euler_drive_now_ = Vec3::Zero();  // euler_drive(s_, f_now_)
  // The gripper schedule, walked forward as the phase advances.
  std::span<const GripEvent> grip_events_;
  std::size_t next_grip_ = 0;
  double gripper_ = 0;
  TrajectorySample out_;
};

// The same movement `factor` times slower (factor >= 1; time scaling, robot/limited_trajectory.hpp):
// factor times the duration, and the start time and segment with it, so the phase they name is
// the same. The rollout is then the request's path at t / factor (a DMP is invariant to tau),
// except from a moving start (start_velocity), whose speed stays what the robot has.
RolloutRequest time_scaled(const RolloutRequest& request, double factor, double skill_tau);

// Convenience: rolls out into `out`, reusing its capacity.
void rollout_into(const SkillModel& model, const RolloutRequest& request, Trajectory& out);
Trajectory rollout(const SkillModel& model, const RolloutRequest& request);

}  // namespace mimic
