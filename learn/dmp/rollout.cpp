#include "learn/dmp/rollout.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/euler_angles.hpp"
#include "learn/dmp/unit_quat_log.hpp"

namespace mimic {
namespace {

Eigen::Vector4d padded(const Vec3& v) { return {v.x(), v.y(), v.z(), 0}; }

void check_point(const std::optional<Vec3>& p, const char* field) {
  if (p && (!p->allFinite() || p->cwiseAbs().maxCoeff() > RolloutRequest::kMaxCoordinate))
    throw InputError(field, "must be three finite coordinates within " +
                                std::to_string(static_cast<int>(RolloutRequest::kMaxCoordinate)) + " m");
}

}  // namespace

void Rollout::reset(const RolloutRequest& r) {
  const Skill& sk = model_->skill();
  check_point(r.start, "start");
  check_point(r.goal, "goal");
  if (r.start_velocity && (!r.start_velocity->allFinite() || r.start_velocity->norm() > RolloutRequest::kMaxStartSpeed))
    throw InputError("start_velocity", "must be three finite components, at most " +
                                           std::to_string(static_cast<int>(RolloutRequest::kMaxStartSpeed)) + " m/s in all");
  if (r.start_orientation && !r.start_orientation->coeffs().allFinite())
    throw InputError("start_orientation", "must be a finite quaternion");
  if (r.goal_orientation && !r.goal_orientation->coeffs().allFinite())
    throw InputError("goal_orientation", "must be a finite quaternion");
  if (r.goal_orientation && sk.params.orientation == OrientationMode::replay)
    throw InputError("goal_orientation",
                     "this skill replays the demo's orientation (orientation=replay); learn it "
                     "with orientation=dmp or euler to ask for a goal orientation");
  const double tau = r.duration.value_or(sk.tau);
  if (!std::isfinite(tau) || tau < 0.01 || tau > 3600)
    throw InputError("duration", "must be between 0.01 and 3600 seconds");
  if (!std::isfinite(r.dt) || r.dt < 1e-4 || r.dt > tau)
    throw InputError("dt", "must be at least 0.0001 s and at most the duration");
  if (!std::isfinite(r.goal_tolerance) || r.goal_tolerance <= 0 || r.goal_tolerance > 1)
    throw InputError("goal_tolerance", "must be in (0, 1] metres");
  if (!std::isfinite(r.max_overtime) || r.max_overtime < 0 ||
      r.max_overtime > SkillModel::kTableSpan - 1)
    throw InputError("max_overtime", "must be in [0, 2] (units of the duration)");
  if (!std::isfinite(r.max_substep) || r.max_substep < 1e-5 || r.max_substep > 0.1)
    throw InputError("max_substep", "must be between 0.00001 and 0.1 seconds");
  if (!std::isfinite(r.start_time) || r.start_time < 0 || r.start_time >= tau)
    throw InputError("start_time", "must be in [0, duration) seconds");
  if (r.segment && (!std::isfinite(*r.segment) || *r.segment < r.dt || *r.segment > 3600))
    throw InputError("segment", "must be at least dt and at most 3600 seconds");
  const double span = (r.continue_past_tau ? tau * (1 + r.max_overtime) : tau) - r.start_time;
  double samples = std::floor(span / r.dt + 1e-9) + 1;
  if (r.segment) samples = std::min(samples, std::floor(*r.segment / r.dt + 1e-9) + 1);
  if (samples > static_cast<double>(r.max_samples))
    throw InputError("dt", "duration / dt gives " + std::to_string(static_cast<long long>(samples)) +
                               " samples, more than the limit of " + std::to_string(r.max_samples));

  request_ = r;
  start_ = r.start.value_or(sk.start);
  goal_ = r.goal.value_or(sk.goal);
  form_ = sk.params.formulation;
  if (form_ == Formulation::original) {
    for (int a = 0; a < 3; ++a)
      if (std::abs(goal_[a] - start_[a]) < 1e-6)
        throw InputError("goal", std::string("the original form scales the demo by goal - start "
                                             "per axis, and start and goal coincide on ") +
                                     (a == 0 ? "x" : a == 1 ? "y" : "z") +
                                     ": learn the skill with formulation=scaled (the default) or modified");
  }
  rk4_ = sk.params.integrator == Integrator::rk4;
  dmp_orientation_ = sk.params.orientation == OrientationMode::dmp;
  euler_orientation_ = sk.params.orientation == OrientationMode::euler;
  switch (sk.params.orientation) {
    case OrientationMode::replay: substep_ = &Rollout::substep<OrientationMode::replay>; break;
    case OrientationMode::dmp: substep_ = &Rollout::substep<OrientationMode::dmp>; break;
    case OrientationMode::euler: substep_ = &Rollout::substep<OrientationMode::euler>; break;
  }
  tau_ = tau;
  K_ = model_->stiffness();
  D_ = model_->damping();
  K_goal_ = padded(K_ * goal_);
  substeps_ = static_cast<int>(std::ceil(r.dt / r.max_substep - 1e-9));
  h_ = r.dt / substeps_;
  inv_tau_ = 1 / tau;
  h_over_tau_ = h_ / tau;
  verlet_damping_ = 1 / (1 + 0.5 * h_over_tau_ * D_);
  decay_h_ = std::exp(-model_->basis().alpha_s() * h_ / tau_);
  decay_half_ = std::exp(-model_->basis().alpha_s() * 0.5 * h_ / tau_);
  scale_ = padded(form_ == Formulation::original ? Vec3(goal_ - start_) : Vec3(K_ * (goal_ - start_)));
  const SpatialScaling scaling = spatial_scaling(sk.goal - sk.start, sk.extent, goal_ - start_);
  transform_.setZero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) transform_(i, j) = scaling.transform(i, j);
  residual_ = padded(scaling.residual);
  on_time_ = static_cast<std::size_t>(std::floor((tau - r.start_time) / r.dt + 1e-9)) + 1;
  capacity_ = static_cast<std::size_t>(samples);

  // The orientation's frame (docs/dmp.md#scaled-exactly): with orientation_follows=path the demo
  // is moved as a rigid whole, its orientation turned by the rotation its path is turned by (R,
  // or the turn that puts the demo's start at a requested start orientation), so the hand meets
  // the object as it did in the demo. The orientation DMPs are equivariant under a constant
  // rotation of the world, so they run in the demo's frame and only their output is turned.
  const Quat demo_start = dmp_orientation_ ? sk.start_orientation : sk.profile.front();
  const OrientationFollows follows = sk.params.orientation_follows;
  const bool follows_path = follows != OrientationFollows::demo;
  const Quat q_start = r.start_orientation ? r.start_orientation->normalized()
                       : follows_path ? Quat(Quat(follows == OrientationFollows::path ? scaling.rotation : scaling.heading) * demo_start)
                                      : demo_start;
  offset_ = q_start * sk.profile.front().conjugate();
  const Quat q_goal = r.goal_orientation ? r.goal_orientation->normalized() : Quat(offset_ * sk.goal_orientation);
  if (!dmp_orientation_) offset_.normalize();
  // W, the hand's turn from the demo's start: the frame of the DMPs' output where it follows the path.
  const Quat hand_turn = Quat(q_start * demo_start.conjugate()).normalized();
  frame_ = follows_path ? hand_turn : Quat::Identity();
  q_goal_ = frame_.conjugate() * q_goal;
  const Quat q_start_in_frame = frame_.conjugate() * q_start;
  // Near the grips the path turns as the hand does (learn/dmp/grip_approach.hpp): by the hand's turn
  // W (the identity for orientation_follows=demo, R's heading for heading, R for path) less R.
  // Not for a replanned segment: its T is taken from the state given, where the grip point's
  // formula does not hold, and it starts from the served state as given.
  grip_turn_.setZero();
  if (form_ == Formulation::scaled && r.start_time == 0 && !model_->grip_neighbourhoods().empty()) {
    const Eigen::AngleAxisd undo(Mat3(hand_turn.toRotationMatrix() * scaling.rotation.transpose()));
    if (undo.angle() > 1e-12) grip_turn_ = undo.angle() * undo.axis();
  }
  if (euler_orientation_) {
    // The requested (or offset) orientations as the angles nearest the demo's own, so the
    // rollout turns the short way; the demo's exact angles when none is asked for (in the
    // demo's frame, its own start).
    const bool start_asked = r.start_orientation && !follows_path;
    const bool asked = start_asked || r.goal_orientation;
    euler_start_ = start_asked ? hand_euler_near(q_start_in_frame, model_->euler_start()) : model_->euler_start();
    euler_goal_ = asked ? hand_euler_near(q_goal_, model_->euler_goal() + (euler_start_ - model_->euler_start()))
                        : model_->euler_goal();
    euler_scale_ = K_ * (euler_goal_ - euler_start_);
  }

  t_ = r.start_time;
  const double u0 = t_ * inv_tau_;
  s_ = std::exp(-model_->basis().alpha_s() * u0);
  x_ = padded(start_);
  v_ = padded(tau * r.start_velocity.value_or(Vec3::Zero()));  // the state is tau x'.
  eta_.setZero();
  q_error_ = q_goal_ * q_start_in_frame.conjugate();
  euler_ = euler_start_;
  euler_tau_rate_.setZero();
  model_->forcing(u0, f_now_);
  // The orientation step's coefficients (substep() derives them); eta starts at rest.
  const double half = 0.5 * h_over_tau_;
  const double a = verlet_damping_ * (1 - half * D_);
  half_step_decay_ = a;
  half_step_gain_ = half * half * (a + 1);
  eta_from_half_step_ = verlet_damping_ / half;
  eta_from_spring_ = half * verlet_damping_;
  half_step_ = dmp_orientation_ ? Vec3(half * half * orientation_spring(f_now_)) : Vec3::Zero();
  map_ = step_map(K_, D_, tau_, h_, rk4_);
  c_now_ = drive(u0, s_, f_now_);
  coupling_now_.setZero();
  coupling_started_ = false;
  euler_drive_now_ = euler_orientation_ ? euler_drive(s_, f_now_) : Vec3::Zero();
  grip_events_ = sk.grip_events;
  next_grip_ = 0;
  gripper_ = sk.grip_initial;
  emitted_ = 0;
  done_ = false;
}

[[gnu::always_inline]] inline Eigen::Vector4d Rollout::drive(double u, double s, const Forcing& f) const {
  const Padded force(f[0], f[1], f[2], 0);
  switch (form_) {
    case Formulation::original: return K_goal_ + scale_.cwiseProduct(force);
    case Formulation::modified: return K_goal_ + K_ * force - s * scale_;
    case Formulation::scaled: break;
  }
  return K_goal_ + transform_ * force + blend_drive(u, K_, D_) * residual_;
}

// K 2 log(g q*) + f_o: the orientation DMP's spring and forcing.
Vec3 Rollout::orientation_spring(const Forcing& f) const {
  return (2 * K_) * unit_quat_log(q_error_) + Vec3(f[3], f[4], f[5]);
}

// The paper's modified DMP on the Euler angles: K g + K f - s K (g - e0).
[[gnu::always_inline]] inline Vec3 Rollout::euler_drive(double s, const Forcing& f) const {
  return K_ * euler_goal_ + K_ * Vec3(f[3], f[4], f[5]) - s * euler_scale_;
}

// One sub-step, compiled per orientation mode: the mode's branches and the forcing's channel
// count resolved at compile time, so the compiler schedules the step as one block.
template <OrientationMode Mode>
void Rollout::substep() {
  constexpr bool euler_orientation = Mode == OrientationMode::euler;
  constexpr bool dmp_orientation = Mode == OrientationMode::dmp;
  const double u = t_ * inv_tau_;
  const double s_mid = s_ * decay_half_, s_end = s_ * decay_h_;
  Forcing f_end;
  const Padded c0 = c_now_;
  model_->forcing<Mode == OrientationMode::replay ? 3 : kForcingChannels>(u + h_over_tau_, f_end);
  const Padded c1 = drive(u + h_over_tau_, s_end, f_end);
  Padded cm = Padded::Zero();
  Vec3 euler_cm = Vec3::Zero();
  if (rk4_) {
    Forcing f_mid;
    // The quaternion step uses f at t only; the Euler angles integrate as the position does.
    model_->forcing<euler_orientation ? kForcingChannels : 3>(u + 0.5 * h_over_tau_, f_mid);
    cm = drive(u + 0.5 * h_over_tau_, s_mid, f_mid);
    if constexpr (euler_orientation) euler_cm = euler_drive(s_mid, f_mid);
  }
  const Padded x = x_;
  const StepMap& m = map_;
  if (request_.coupling) [[unlikely]] {
    // Evaluated at the sub-step's start and extrapolated linearly from the one before across it
    // (the step map takes the drive at the start, middle and end): the coupled acceleration then
    // steps by the term's second difference between sub-steps, not its first, so the path's jerk
    // stays what a robot's torque-rate limit allows.
    CouplingState state{u, x_.head<3>(), v_.head<3>(), goal_, last_orientation_, gripper_};
    const Vec3 term = request_.coupling->term(state);
    const Padded c = padded(term.allFinite() ? term : Vec3::Zero());
    const Padded slope = coupling_started_ ? Padded(c - coupling_now_) : Padded(Padded::Zero());
    coupling_now_ = c;
    coupling_started_ = true;
    const Padded c_mid = c + 0.5 * slope, c_end = c + slope;
    x_ = m.p_xx * x + m.p_xv * v_ + m.g0_x * (c0 + c) + m.gm_x * (cm + c_mid) + m.g1_x * (c1 + c_end);
    v_ = m.p_vx * x + m.p_vv * v_ + m.g0_v * (c0 + c) + m.gm_v * (cm + c_mid) + m.g1_v * (c1 + c_end);
  } else {
    x_ = m.p_xx * x + m.p_xv * v_ + m.g0_x * c0 + m.gm_x * cm + m.g1_x * c1;
    v_ = m.p_vx * x + m.p_vv * v_ + m.g0_v * c0 + m.gm_v * cm + m.g1_v * c1;
  }
  if constexpr (euler_orientation) {
    // The same linear step as the position's, on the angles' own drive.
    const Vec3 euler_c0 = euler_drive_now_, euler_c1 = euler_drive(s_end, f_end), e = euler_;
    euler_ = m.p_xx * e + m.p_xv * euler_tau_rate_ + m.g0_x * euler_c0 + m.gm_x * euler_cm + m.g1_x * euler_c1;
    euler_tau_rate_ = m.p_vx * e + m.p_vv * euler_tau_rate_ + m.g0_v * euler_c0 + m.gm_v * euler_cm + m.g1_v * euler_c1;
    euler_drive_now_ = euler_c1;
  }
  if constexpr (dmp_orientation) {
    // tau eta' = K 2 log(g q*) - D eta + f_o,  q' = (1/2) (eta / tau) q: velocity Verlet on the
    // rotation group (second order, one log and one exp per step), the damping taken
    // trapezoidally so the step stays stable for any D. With a = h / (2 tau) and the spring
    // S = K 2 log(g q*) + f_o, one step is
    //   eta_half = eta + a (S - D eta),  q <- exp(a eta_half) q,  eta <- (eta_half + a S') / (1 + a D)
    // which, eliminating eta, is a recurrence on the half-step rotation r = a eta_half alone:
    //   r' = A r + a^2 (A + 1) S',  A = (1 - a D) / (1 + a D).
    // The state is r and the error g q* (q' = exp(r) q makes it g q* exp(r)*), so the chain of
    // dependent operations that bounds a step's speed is exp, one product, log and one
    // multiply-add; eta and q are read off it (docs/performance.md#rollout).
    q_error_ = q_error_ * quat_exp(half_step_).conjugate();
    const Vec3 f_o(f_end[3], f_end[4], f_end[5]);
    const Vec3 log_error = unit_quat_log(q_error_);
    eta_ = eta_from_half_step_ * half_step_ + eta_from_spring_ * ((2 * K_) * log_error + f_o);
    // The log's term last: the rest does not wait for it.
    half_step_ = (half_step_decay_ * half_step_ + half_step_gain_ * f_o) + (half_step_gain_ * 2 * K_) * log_error;
  }
  t_ += h_;
  s_ = s_end;
  f_now_ = f_end;
  c_now_ = c1;
}

void Rollout::emit(TrajectorySample& out) {
  const double u = t_ * inv_tau_;
  out.t = request_.start_time + static_cast<double>(emitted_) * request_.dt;
  out.position = x_.head<3>();
  out.velocity = v_.head<3>() * inv_tau_;
  if (request_.coupling) [[unlikely]]
    out.acceleration = ((c_now_ + coupling_now_ - K_ * x_ - D_ * v_) * (inv_tau_ * inv_tau_)).head<3>();
  else
    out.acceleration = ((c_now_ - K_ * x_ - D_ * v_) * (inv_tau_ * inv_tau_)).head<3>();
  if (!grip_turn_.isZero(0)) [[unlikely]] approach_grip_as_hand(u, out);
  if (dmp_orientation_) {
    // q_error_ drifts from unit length by rounding only (exp gives unit quaternions), so one
    // Newton step of 1 / |q| normalizes it to double precision without a sqrt and a division,
    // which cost a sixth of a step here.
    const Quat q = frame_ * (q_error_.conjugate() * q_goal_);
    out.orientation.coeffs() = (1.5 - 0.5 * q.squaredNorm()) * q.coeffs();
    out.angular_velocity = frame_ * (eta_ * inv_tau_);
  } else if (euler_orientation_) {
    const GripperMotion motion = gripper_motion_from_hand_euler(euler_, euler_tau_rate_ * inv_tau_);
    out.orientation = frame_ * motion.orientation;
    out.angular_velocity = frame_ * motion.angular_velocity;
  } else {
    Quat q;
    Vec3 w_u;
    model_->profile(u, q, w_u);
    out.orientation = offset_ * q;
    out.angular_velocity = offset_ * w_u * inv_tau_;
  }
  while (next_grip_ < grip_events_.size() && grip_events_[next_grip_].u <= u) gripper_ = grip_events_[next_grip_++].value;
  out.gripper = gripper_;
  last_orientation_ = out.orientation;
  ++emitted_;
  const bool past_tau = emitted_ >= on_time_;
  const bool within = (x_.head<3>() - goal_).squaredNorm() <= request_.goal_tolerance * request_.goal_tolerance;
  done_ = emitted_ >= capacity_ || (past_tau && (!request_.continue_past_tau || within));
}

// Inside a grip's neighbourhood, the path turned by W R^T about the grip point, which the plain
// rollout reaches exactly at x0 + T (x_d - x0_d) + r b(u) (docs/dmp.md#grip-approach).
void Rollout::approach_grip_as_hand(double u, TrajectorySample& out) const {
  if (const GripNeighbourhood* n = grip_neighbourhood_at(u))
    apply_grip_turn(out, {grip_point(*n), grip_turn_, plateau_weight(n->window, u)}, inv_tau_);
}

Vec3 Rollout::plain_position(const Vec3& served, double u) const {
  const GripNeighbourhood* n = grip_neighbourhood_at(u);
  if (!n) return served;
  const double theta = grip_turn_.norm(), w = plateau_weight(n->window, u).w;
  const Vec3 c = grip_point(*n);
  return c + Eigen::AngleAxisd(-w * theta, grip_turn_ / theta) * (served - c);
}

const GripNeighbourhood* Rollout::grip_neighbourhood_at(double u) const {
  if (grip_turn_.isZero(0)) return nullptr;
  for (const GripNeighbourhood& n : model_->grip_neighbourhoods())
    if (u > n.window.begin && u < n.window.end) return &n;
  return nullptr;
}

Vec3 Rollout::grip_point(const GripNeighbourhood& n) const {
  return start_ + transform_.topLeftCorner<3, 3>() * n.from_start + blend(n.u) * residual_.head<3>();
}

void Rollout::next_into(TrajectorySample& out) {
  if (emitted_ > 0)
    for (int i = 0; i < substeps_; ++i) (this->*substep_)();
  emit(out);
}

const TrajectorySample& Rollout::next() {
  next_into(out_);
  return out_;
}

RolloutRequest time_scaled(const RolloutRequest& request, double factor, double skill_tau) {
  RolloutRequest r = request;
  r.duration = factor * request.duration.value_or(skill_tau);
  r.start_time = factor * request.start_time;
  if (request.segment) r.segment = factor * *request.segment;
  return r;
}

void rollout_into(const SkillModel& model, const RolloutRequest& request, Trajectory& out) {
  Rollout r(model);
  r.reset(request);
  // Written in place: a trajectory reused for the next request keeps its samples' storage, and
  // resizing it to the same size constructs nothing.
  out.samples.resize(r.capacity());
  std::size_t n = 0;
  while (!r.done()) r.next_into(out.samples[n++]);
  out.samples.resize(n);
  out.goal_distance = r.distance_to_goal();
  out.reached_goal = out.goal_distance <= request.goal_tolerance;
}

Trajectory rollout(const SkillModel& model, const RolloutRequest& request) {
  Trajectory t;
  rollout_into(model, request, t);
  return t;
}

}  // namespace mimic
