#include "learn/features/hand/hand_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace mimic {
namespace {

constexpr int kLandmarks = 21;
constexpr int kMostGroups = 4;

using Votes = std::array<std::optional<double>, kLandmarks>;
using Members = std::array<bool, kLandmarks>;

struct Group {
  double depth = 0;  // median vote
  Members member{};
  int count = 0;
};

// The median of n values (the mean of the middle two for even n); sorts them. Allocation-free.
double median(std::array<double, kLandmarks>& v, int n) {
  std::sort(v.begin(), v.begin() + n);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Members within tol of `centre` among the votes still free, centred twice on their own median
// (a member at the group's edge moves a mean; the median holds).
Group gather(const Votes& votes, const Members& taken, double centre, double tol) {
  Group g;
  g.depth = centre;
  for (int pass = 0; pass < 2; ++pass) {
    std::array<double, kLandmarks> member_votes;
    int n = 0;
    for (int j = 0; j < kLandmarks; ++j) {
      g.member[j] = votes[j] && !taken[j] && std::abs(*votes[j] - g.depth) <= tol;
      if (g.member[j]) member_votes[n++] = *votes[j];
    }
    g.count = n;
    if (n == 0) return g;
    g.depth = median(member_votes, n);
  }
  return g;
}

// Groups of votes that agree, largest first (ties: the nearer first).
std::vector<Group> groups_of(const Votes& votes, double tol, int min_count) {
  std::vector<Group> out;
  Members taken{};
  while (static_cast<int>(out.size()) < kMostGroups) {
    int best_count = 0;
    double best_centre = 0;
    for (int i = 0; i < kLandmarks; ++i) {
      if (!votes[i] || taken[i]) continue;
      int n = 0;
      for (int j = 0; j < kLandmarks; ++j) n += votes[j] && !taken[j] && std::abs(*votes[j] - *votes[i]) <= tol;
      if (n > best_count || (n == best_count && *votes[i] < best_centre)) best_count = n, best_centre = *votes[i];
    }
    if (best_count < min_count) break;
    Group g = gather(votes, taken, best_centre, tol);
    if (g.count < min_count) break;
    for (int j = 0; j < kLandmarks; ++j) taken[j] = taken[j] || g.member[j];
    out.push_back(g);
  }
  return out;
}

// Position and scale of the metric hand for one group: the depth from the group's votes
// (recomputed with the fitted scale), (x, y, s) by least squares on the rays:
// ray_i.xy (depth + s W_i.z) = (x, y) + s W_i.xy, linear in all three.
std::optional<HandFit> place(const std::array<Vec3, kLandmarks>& w, const std::array<Vec3, kLandmarks>& ray,
                             const SkinDepths& skin, const Group& g, double on_hand_tolerance) {
  double s = 1, depth = g.depth;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  for (int pass = 0; pass < 2; ++pass) {
    if (pass > 0) {
      std::array<double, kLandmarks> member_votes;
      int n = 0;
      for (int i = 0; i < kLandmarks; ++i)
        if (g.member[i]) member_votes[n++] = *skin[i] + below_skin(i) - s * w[i].z();
      depth = median(member_votes, n);
    }
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (int i = 0; i < kLandmarks; ++i)
      for (int a = 0; a < 2; ++a) {
        Eigen::Vector3d row = Eigen::Vector3d::Zero();
        row[a] = 1;
        row[2] = w[i][a] - ray[i][a] * w[i].z();
        ata += row * row.transpose();
        atb += row * (ray[i][a] * depth);
      }
    const Eigen::Vector3d sol = ata.ldlt().solve(atb);
    if (!sol.allFinite() || !(sol[2] > 0)) return std::nullopt;
    xy = sol.head<2>();
    s = sol[2];
  }
  HandFit fit;
  // Where a landmark's own depth lies on the placed hand (within on_hand_tolerance of where the
  // shape puts that joint), the joint sits at that measured depth on its own ray: a depth camera
  // sees the skin to millimetres, while MediaPipe's 3D shape can be centimetres off in a curled
  // finger. Elsewhere (the wall behind, no depth) it sits where the placed shape puts it.
  for (int i = 0; i < kLandmarks; ++i) {
    const Vec3 shaped = Vec3(xy.x(), xy.y(), depth) + s * w[i];
    const bool on_hand = skin[i] && std::abs(*skin[i] + below_skin(i) - shaped.z()) <= on_hand_tolerance;
    fit.joints[i] = on_hand ? Vec3(ray[i] * (*skin[i] + below_skin(i))) : shaped;
  }
  fit.scale = s;
  fit.origin = Vec3(xy.x(), xy.y(), depth);
  fit.agreed = g.count;
  fit.visible_wrist = ray[0] * (fit.joints[0].z() - below_skin(0));
  return fit;
}

}  // namespace

double below_skin(int landmark) {
  if (landmark == 0) return 0.020;
  if (landmark <= 4) return landmark == 1 ? 0.013 : 0.010;
  switch ((landmark - 5) % 4) {
    case 0: return 0.010;  // MCP
    case 1: return 0.009;  // PIP
    case 2: return 0.008;  // DIP
    default: return 0.007;  // tip
  }
}

SkinDepths skin_depths(const HandObservation& hand, const DepthImageView& image, const HandFitOptions& o) {
  SkinDepths skin;
  for (int i = 0; i < kLandmarks; ++i) skin[i] = robust_depth(image, hand.px[i].x(), hand.px[i].y(), o.depth);
  return skin;
}

std::optional<HandFit> fit_hand(const HandObservation& hand, const SkinDepths& skin, const CameraModel& camera,
                                const HandFitOptions& o, std::optional<double> expected_scale) {
  std::array<Vec3, kLandmarks> ray;  // optical-frame point at depth 1 through each pixel
  for (int i = 0; i < kLandmarks; ++i) ray[i] = camera.optical(hand.px[i].x(), hand.px[i].y(), 1.0);
  Votes votes;
  for (int i = 0; i < kLandmarks; ++i) {
    const double shape_z = hand.world ? (*hand.world)[i].z() : 0.0;
    if (skin[i]) votes[i] = *skin[i] + below_skin(i) - shape_z;
  }
  const std::vector<Group> groups = groups_of(votes, o.agree_tolerance, o.min_agreeing);
  if (groups.empty()) return std::nullopt;

  if (!hand.world) {
    const Group& g = groups.front();
    HandFit fit;
    for (int i = 0; i < kLandmarks; ++i)
      fit.joints[i] = ray[i] * (g.member[i] ? *skin[i] + below_skin(i) : g.depth);
    fit.agreed = g.count;
    fit.visible_wrist = ray[0] * (fit.joints[0].z() - below_skin(0));
    return fit;
  }
  // The largest group whose scale is within scale_tolerance of the expected one; when none is,
  // the one nearest it (the track's plausibility check then sees the odd size).
  std::optional<HandFit> best;
  double best_cost = 0;
  for (const Group& g : groups) {
    auto fit = place(*hand.world, ray, skin, g, o.on_hand_tolerance);
    if (!fit) continue;
    if (!expected_scale) return fit;  // the largest group
    const double cost = std::abs(std::log(fit->scale / *expected_scale));
    if (cost <= std::log1p(o.scale_tolerance)) return fit;
    if (!best || cost < best_cost) best = fit, best_cost = cost;
  }
  return best;
}

}  // namespace mimic
