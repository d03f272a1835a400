#pragma once
// What a trajectory asks of a robot, limit by limit, and how slow it must run to ask no more than
// the robot gives (docs/robot.md#limits).
//
// A path run `factor` times slower (t -> factor t, the same poses) has velocities / factor,
// accelerations / factor^2 and jerks / factor^3, and the joint torques of following it exactly are
// G(q) + (M(q) qdd + C(q, qd) qd) / factor^2. So one pass over the trajectory at its own timing,
// with the joint path of robot/path_ik.hpp, gives the peaks at any factor (RateProfile::at) and
// the least factor that brings every rate within limit_fraction of its limit (least_factor).
// A step from rest at the first sample, and to rest after the last (the robot holds the end),
// counts as a change within one control period.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "robot/path_ik.hpp"
#include "robot/robot.hpp"

namespace mimic::robot {

enum class Limit : int {
  translational_velocity,
  translational_acceleration,
  translational_jerk,
  rotational_velocity,
  rotational_acceleration,
  rotational_jerk,
  joint_position,
  joint_velocity,
  joint_acceleration,
  joint_jerk,
  joint_torque,
  joint_torque_rate,
};
inline constexpr int kLimitCount = 12;
inline constexpr int kCartesianLimitCount = 6;
const char* limit_name(Limit l);  // "rotational_velocity"
const char* limit_unit(Limit l);  // "rad/s"
bool is_joint_limit(Limit l);

struct LimitPeak {
  double peak = 0;   // the largest magnitude; joint_position: the joint's value nearest its limit
  double limit = 0;  // of that joint for joint limits; joint_position: the limit it nears
  double t = 0;      // s, when
  int joint = -1;    // 0-based, joint limits only
  double margin = 0; // limit - peak; joint_position: the distance inside the limit (negative: beyond)
};

struct Feasibility {
  std::array<LimitPeak, kLimitCount> peaks{};
  bool joints_checked = false;      // the joint limits were checked (on a reachable path)
  double joint_position_margin = 0; // rad the planning keeps joints inside their range
  const LimitPeak& operator[](Limit l) const { return peaks[static_cast<std::size_t>(l)]; }
  LimitPeak& operator[](Limit l) { return peaks[static_cast<std::size_t>(l)]; }
  bool within(Limit l) const;       // joint_position: at least joint_position_margin inside
  bool within_limits() const;       // every limit checked
  // peak / limit (joint_position: required margin vs margin, 1 at the required margin).
  double ratio(Limit l) const;
  Limit worst() const;              // the checked limit with the largest ratio
};

struct TimeScale {
  double factor = 1;
  std::optional<Limit> binding;  // the limit that sets the factor (none: 1, within every limit)
};

class RateProfile {
 public:
  // The trajectory's Cartesian rates; with a (reachable) joint path also the joint rates and the
  // torques of following it. from_rest: the robot is at rest before the first sample (not
  // moving at its velocity already); to_rest: it holds the last sample after it (the trajectory
  // is a whole movement, not a segment).
  RateProfile(const Robot& robot, const Trajectory& trajectory, const JointPath* path = nullptr, bool from_rest = true,
              bool to_rest = true);

  // The peaks of the same path run `factor` times slower.
  Feasibility at(double factor) const;
  // The least factor >= 1 within limit_fraction of every rate limit; nullopt when none is (a
  // joint torque that gravity alone exceeds). The position limits do not depend on the factor.
  std::optional<TimeScale> least_factor() const;

 private:
  // A magnitude at time t that scales as 1 / factor^power; per limit the largest per power
  // (1 to 3) and joint (-1 for the Cartesian limits) is kept.
  struct Term {
    double value = -1, t = 0;
  };
  using Slots = std::array<std::array<Term, kArmDof + 1>, 3>;
  void add(Limit l, int power, int joint, double value, double t);
  double limit_of(Limit l, int joint) const;

  const Robot* robot_;
  std::array<Slots, kLimitCount> terms_{};
  bool joints_ = false;
  LimitPeak position_;  // joint_position: independent of the factor
  // Torques along the path: gravity and the rest at factor 1 (and their time derivatives), per sample.
  std::vector<double> t_;
  std::vector<JointVector> gravity_, dynamic_, gravity_rate_, dynamic_rate_;
  JointVector start_dynamic_ = JointVector::Zero(), end_dynamic_ = JointVector::Zero();
};

// A problem-detail sentence for a limit past itself: "rotational_velocity peaks at 12.5 rad/s at
// t = 1.234 s (limit 2.5 rad/s)", with the joint for joint limits.
std::string describe_peak(const RobotLimits& limits, Limit l, const LimitPeak& p);

}  // namespace mimic::robot
