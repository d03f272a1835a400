#pragma once
// A trajectory within a robot's limits by construction: made, checked along its joint path
// (robot/path_ik.hpp) and against every limit (robot/limit_check.hpp), and, where it asks more
// than the robot gives, made again uniformly slower by the least factor that fits; or refused,
// naming the limit (a limit slowing cannot cure: a joint's position, the reach).
//
// The maker is a callable (factor, out): the same movement `factor` times slower, as a DMP
// rollout with factor times the duration is (learn/dmp/rollout.hpp time_scaled). The robot library
// knows no DMP: plan/limited_rollout.hpp binds one. Its trajectory's ends are then eased
// (robot/ease.hpp), so a movement that starts with an acceleration step is not slowed for it.
#include <functional>
#include <optional>

#include "core/error.hpp"
#include "robot/ease.hpp"
#include "robot/grasp_symmetry.hpp"
#include "robot/limit_check.hpp"

namespace mimic::robot {

struct LimitOptions {
  bool time_scaling = true;    // false: a trajectory past a rate limit is refused, not slowed
  bool joint_check = true;     // false: the Cartesian limits only (no inverse kinematics)
  // s between the samples of the joint path solved; 0: every sample served. What a robot executes
  // is the served samples (its controller interpolates between them), so they are what is
  // checked: a coarser grid misses the peaks of a spline's kinks between its points (a joint's
  // acceleration under-read by up to a fifth on a 10 ms grid of a 1 kHz trajectory).
  double check_spacing = 0;
  double max_factor = 100;     // a path that needs more is refused (a near-singular path)
  // A parallel-jaw gripper's symmetry: the orientation turned by pi about the approach may be
  // served where the made one leaves a joint's range (robot/grasp_symmetry.hpp).
  bool gripper_symmetry = true;
  // The ends: eased from and to rest (robot/ease.hpp) where the trajectory starts at rest and is
  // a whole movement (ease.in / ease.out false: a moving start, a segment of a movement), and
  // the steps from and to rest counted against the limits likewise.
  Ease ease;
};

struct LimitedTrajectory {
  Trajectory trajectory;
  Feasibility feasibility;  // of `trajectory`
  TimeScale scale;          // how much slower than asked it was made (1: as asked)
  Eased eased;              // s the eased ends added
  JointVector start_q = JointVector::Zero();  // where the arm starts (the joint path's first sample)
  // The orientation served is the made one turned by pi about the approach (robot/grasp_symmetry.hpp):
  // the made one leaves a joint's range, the turned one fits better. The same for every sample.
  bool turned_about_approach = false;
};

// Refused: a limit the trajectory would break (and time scaling cannot or may not cure), or a
// pose out of reach. An InputError naming `field` (duration, start, goal), so a CLI prints one
// line and the server answers 422.
class LimitError : public InputError {
 public:
  enum class Kind { limit, unreachable };
  LimitError(Kind kind, std::string field, const std::string& message, std::optional<Limit> limit, double t)
      : InputError(std::move(field), message), kind_(kind), limit_(limit), t_(t) {}
  Kind kind() const { return kind_; }
  std::optional<Limit> limit() const { return limit_; }
  double t() const { return t_; }

 private:
  Kind kind_;
  std::optional<Limit> limit_;
  double t_;
};

using TrajectoryMaker = std::function<void(double factor, Trajectory& out)>;

LimitedTrajectory limit_trajectory(const Robot& robot, const TrajectoryMaker& make, const LimitOptions& options = {});

// A trajectory as it is (a file, a served one) against the limits: its feasibility, and the first
// time out of reach if there is one (then the joint limits are unchecked).
struct Assessment {
  Feasibility feasibility;
  JointVector start_q = JointVector::Zero();
  std::optional<double> unreachable_at;
  std::string unreachable_reason;
};
Assessment assess_trajectory(const Robot& robot, const Trajectory& trajectory, const LimitOptions& options = {});

}  // namespace mimic::robot
