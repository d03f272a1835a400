#pragma once
// Rolling a skill out for a new start and goal.
//
// Rollout is the scratch state (Pinocchio's Data beside the immutable SkillModel): reset() checks
// a request and may allocate nothing; next() integrates up to the next output sample and
// allocates nothing (a test counts allocations). Integration runs in sub-steps of at most 1 ms
// whatever the output spacing dt, RK4 (default) or explicit Euler for the position; the
// quaternion DMP uses a semi-implicit step on the rotation group (exp map), which keeps the
// quaternion unit-length by construction.
// Time semantics: tau is the duration (the demo's by default); output samples are at t = k dt.
// After tau the rollout continues, while the position is farther than goal_tolerance from the
// goal, for at most max_overtime * tau (continue_past_tau = false stops at tau).
#include <optional>

#include "core/trajectory.hpp"
#include "learn/dmp/skill_model.hpp"

namespace mimic {

struct RolloutRequest {
  std::optional<Vec3> start;  // default: the demo's start
  std::optional<Vec3> goal;   // default: the demo's goal
  std::optional<Quat> start_orientation;  // replay: rotates the demo profile to start here
  std::optional<Quat> goal_orientation;   // only with orientation=dmp
  std::optional<double> duration;         // tau in seconds; default: the demo's duration
  double dt = 0.01;
  double goal_tolerance = 1e-4;  // metres
  bool continue_past_tau = true;
  double max_overtime = 2.0;  // in units of tau
  std::size_t max_samples = 100000;
};

class Rollout {
 public:
  static constexpr double kMaxSubstep = 1e-3;

  explicit Rollout(const SkillModel& model) : model_(&model) {}
  // Throws InputError naming the request field at fault.
  void reset(const RolloutRequest& request);
  bool done() const { return done_; }
  // The next output sample (the first call gives t = 0).
  const TrajectorySample& next();
  // Upper bound of the samples this request produces (to preallocate).
  std::size_t capacity() const { return capacity_; }
  double distance_to_goal() const { return (x_ - goal_).norm(); }

 private:
  struct Derivative {
    Vec3 dx, dv;
  };
  Derivative position_derivative(double u, const Vec3& x, const Vec3& v, double s,
                                 const Forcing& f) const;
  void substep();
  void emit();

  const SkillModel* model_;
  RolloutRequest request_;
  bool original_ = false, rk4_ = true, dmp_orientation_ = false, done_ = true;
  double tau_ = 1, h_ = 1e-3, K_ = 0, D_ = 0, decay_h_ = 1, decay_half_ = 1;
  int substeps_ = 1;
  std::size_t emitted_ = 0, on_time_ = 0, capacity_ = 0;
  Vec3 start_, goal_, scale_;  // scale_: (g - x0) (original) or K (g - x0) (modified)
  Quat offset_ = Quat::Identity(), q_goal_ = Quat::Identity();
  // State.
  double t_ = 0, s_ = 1;
  Vec3 x_, v_, eta_;
  Quat q_ = Quat::Identity();
  Forcing f_now_{};
  TrajectorySample out_;
};

// Convenience: rolls out into `out`, reusing its capacity.
void rollout_into(const SkillModel& model, const RolloutRequest& request, Trajectory& out);
Trajectory rollout(const SkillModel& model, const RolloutRequest& request);

}  // namespace mimic
