#include "learn/features/hand/palm_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Dense>

namespace mimic {
namespace {

constexpr int kPalm = static_cast<int>(kPalmLandmarks.size());
constexpr int kParams = 7;                         // T (3), log s, rotation (3)
constexpr int kResiduals = 2 * kPalm + kPalm + 3 + 1;  // 2D, depth, prior, depth anchor
constexpr double kAnchorSigma = 0.1;               // m: holds T.z only where no palm landmark has depth
constexpr double kMadToSigma = 1.4826;             // a normal scatter's sigma over its median |r|
using Params = Eigen::Matrix<double, kParams, 1>;
using Residuals = Eigen::Matrix<double, kResiduals, 1>;
using Jacobian = Eigen::Matrix<double, kResiduals, kParams>;

Mat3 hat(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Mat3 exp_so3(const Vec3& w) {
  const double a = w.norm();
  return a < 1e-12 ? Mat3(Mat3::Identity() + hat(w)) : Mat3(Eigen::AngleAxisd(a, w / a).toRotationMatrix());
}

Vec3 log_so3(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// d log(A exp(w)) / dw at w = 0, for log(A) = phi: SO(3)'s inverse right Jacobian.
Mat3 inverse_right_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  const Mat3 h = hat(phi);
  if (t < 1e-6) return Mat3::Identity() + 0.5 * h;
  return Mat3::Identity() + 0.5 * h + (1 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t))) * h * h;
}

struct Evidence {
  const PalmObservation& obs;
  const PalmPoints& shape;
  std::array<Eigen::Vector2d, kPalm> ray;  // normalized image coordinates (depth 1)
  std::array<double, kPalm> pixel;         // one pixel in normalized coordinates at each landmark
  Mat3 prior;
  double anchor;
  const PalmNoise& noise;
};

// Residuals (each over its sigma) and their Jacobian at pose (rot, t, s), for a rotation step
// rot exp(w) about the palm's own axes.
void linearize(const Evidence& ev, const Mat3& rot, const Vec3& t, double s, Residuals& e, Jacobian& j) {
  j.setZero();
  for (int k = 0; k < kPalm; ++k) {
    const Vec3 local = rot * ev.shape[k];
    const Vec3 x = t + s * local;
    Eigen::Matrix<double, 3, kParams> dx;
    dx.leftCols<3>() = Mat3::Identity();
    dx.col(3) = s * local;
    dx.rightCols<3>() = -s * rot * hat(ev.shape[k]);
    Eigen::Matrix<double, 2, 3> dn;
    dn << 1 / x.z(), 0, -x.x() / (x.z() * x.z()), 0, 1 / x.z(), -x.y() / (x.z() * x.z());
    const double px = ev.pixel[k] * ev.noise.pixel;
    e.segment<2>(2 * k) = (x.head<2>() / x.z() - ev.ray[k]) / px;
    j.middleRows<2>(2 * k) = dn * dx / px;
    const auto& d = ev.obs.depth[static_cast<std::size_t>(k)];
    e[2 * kPalm + k] = d ? (x.z() - *d) / ev.noise.depth : 0.0;
    if (d) j.row(2 * kPalm + k) = dx.row(2) / ev.noise.depth;
  }
  const Vec3 phi = log_so3(ev.prior.transpose() * rot);
  e.segment<3>(3 * kPalm) = phi / ev.noise.view;
  j.block<3, 3>(3 * kPalm, 4) = inverse_right_jacobian(phi) / ev.noise.view;
  e[kResiduals - 1] = (t.z() - ev.anchor) / kAnchorSigma;
  j(kResiduals - 1, 2) = 1 / kAnchorSigma;
}

// Iteratively reweighted least squares: each landmark's pixel, each depth and MediaPipe's view
// weighs 1 / (1 + r^2 / c^2) (Cauchy, r its residual in sigmas): a landmark hidden by the held
// object, a pixel that reads the wall, a view MediaPipe mirrored count less the further off they are.
Residuals cauchy_weights(const Residuals& e, double c2) {
  Residuals w = Residuals::Ones();
  for (int k = 0; k < kPalm; ++k) {
    w.segment<2>(2 * k).setConstant(1 / (1 + e.segment<2>(2 * k).squaredNorm() / c2));
    w[2 * kPalm + k] = 1 / (1 + e[2 * kPalm + k] * e[2 * kPalm + k] / c2);
  }
  w.segment<3>(3 * kPalm).setConstant(1 / (1 + e.segment<3>(3 * kPalm).squaredNorm() / c2));
  return w;
}

Vec3 centroid(const PalmPoints& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : p) c += v;
  return c / kPalm;
}

PalmPoints centred(PalmPoints p) {
  const Vec3 c = centroid(p);
  for (Vec3& v : p) v -= c;
  return p;
}

double robust_scale(std::vector<double>& abs_residuals) {
  if (abs_residuals.empty()) return 0;
  auto mid = abs_residuals.begin() + static_cast<long>(abs_residuals.size() / 2);
  std::nth_element(abs_residuals.begin(), mid, abs_residuals.end());
  return kMadToSigma * *mid;
}

}  // namespace

PalmPoints PalmPose::points(const PalmPoints& shape) const {
  PalmPoints out;
  for (int k = 0; k < kPalm; ++k) out[k] = centre + scale * rotation * shape[k];
  return out;
}

Mat3 best_rotation(const PalmPoints& a, const PalmPoints& b) {
  Mat3 h = Mat3::Zero();
  for (int k = 0; k < kPalm; ++k) h += b[k] * a[k].transpose();
  const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

PalmPoints palm_shape(const std::vector<PalmPoints>& palms) {
  std::vector<PalmPoints> c;
  c.reserve(palms.size());
  for (const PalmPoints& p : palms) c.push_back(centred(p));
  PalmPoints shape = c.front();
  std::vector<double> v(c.size());
  for (int round = 0; round < 4; ++round) {
    std::vector<PalmPoints> aligned;
    aligned.reserve(c.size());
    for (const PalmPoints& p : c) {
      const Mat3 r = best_rotation(p, shape);
      PalmPoints q;
      for (int k = 0; k < kPalm; ++k) q[k] = r * p[k];
      aligned.push_back(q);
    }
    // The median of each coordinate: a frame whose palm MediaPipe got wrong does not bend it.
    for (int k = 0; k < kPalm; ++k)
      for (int a = 0; a < 3; ++a) {
        for (std::size_t f = 0; f < aligned.size(); ++f) v[f] = aligned[f][k][a];
        auto mid = v.begin() + static_cast<long>(v.size() / 2);
        std::nth_element(v.begin(), mid, v.end());
        shape[k][a] = *mid;
      }
    shape = centred(shape);
  }
  return shape;
}

namespace {

// What a frame's fit says about the scatters it was given (variance components, Foerstner): per
// evidence, the sum of its weighted squared residuals (each over its sigma) and its redundancy,
// the share of its residuals the fit did not absorb (sum of 1 - its hat matrix diagonal). Their
// ratio is (sigma_true / sigma_given)^2: a plain scatter of the residuals would be too small,
// each frame's five depths fitting the hand's tilt and distance.
struct Components {
  double pixel_sq = 0, pixel_redundancy = 0, depth_sq = 0, depth_redundancy = 0, view_sq = 0, view_redundancy = 0;
};

// The Cauchy loss of the residuals, grouped as cauchy_weights() weighs them: what the fit minimizes.
double robust_cost(const Residuals& e, double c2) {
  double cost = 0;
  for (int k = 0; k < kPalm; ++k) {
    cost += c2 * std::log1p(e.segment<2>(2 * k).squaredNorm() / c2);
    cost += c2 * std::log1p(e[2 * kPalm + k] * e[2 * kPalm + k] / c2);
  }
  cost += c2 * std::log1p(e.segment<3>(3 * kPalm).squaredNorm() / c2);
  return cost + e[kResiduals - 1] * e[kResiduals - 1];
}

// The rotation whose palm normal is `rotation`'s reflected about the line of sight to the palm
// (the other pose a planar palm's image admits), turned there by the least rotation.
Mat3 mirrored_tilt(const Mat3& rotation, const PalmPoints& shape, const Vec3& centre) {
  Eigen::Matrix<double, 3, kPalm> m;
  for (int k = 0; k < kPalm; ++k) m.col(k) = shape[k];
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, kPalm>> svd(m, Eigen::ComputeFullU);
  const Vec3 n = rotation * svd.matrixU().col(2), v = centre.normalized();
  const Vec3 reflected = 2 * n.dot(v) * v - n;
  return Quat::FromTwoVectors(n, reflected).toRotationMatrix() * rotation;
}

// Iteratively reweighted Gauss-Newton from `start`; the pose and its robust cost.
std::optional<std::pair<PalmPose, double>> gauss_newton(const Evidence& ev, const Mat3& start, const PalmFitOptions& o,
                                                        double c2) {
  PalmPose pose;
  pose.rotation = start;
  pose.centre = ev.obs.centre;
  pose.scale = ev.obs.scale;
  Residuals e, w;
  Jacobian j;
  for (int it = 0; it < o.iterations; ++it) {
    linearize(ev, pose.rotation, pose.centre, pose.scale, e, j);
    w = cauchy_weights(e, c2);
    const Eigen::Matrix<double, kParams, kParams> a = j.transpose() * w.asDiagonal() * j;
    const Params step = a.ldlt().solve(-(j.transpose() * w.cwiseProduct(e)));
    if (!step.allFinite()) return std::nullopt;
    pose.centre += step.head<3>();
    pose.scale *= std::exp(std::clamp(step[3], -0.5, 0.5));
    pose.rotation = pose.rotation * exp_so3(step.tail<3>());
    if (!(pose.centre.z() > 0)) return std::nullopt;
    if (step.norm() < 1e-10) break;
  }
  linearize(ev, pose.rotation, pose.centre, pose.scale, e, j);
  return std::pair{pose, robust_cost(e, c2)};
}

std::optional<PalmPose> fit_palm_detail(const PalmObservation& obs, const PalmPoints& shape, const CameraModel& camera,
                                        const PalmNoise& noise, const PalmFitOptions& o, Components* components) {
  if (!(obs.centre.z() > 0) || !(obs.scale > 0)) return std::nullopt;
  // MediaPipe's palm as seen along the line of sight to it (the least rotation taking the
  // optical axis onto that line: the crop's axes are the image's), turned onto the shape.
  const Mat3 seen = Quat::FromTwoVectors(Vec3::UnitZ(), obs.centre.normalized()).toRotationMatrix();
  Evidence ev{obs, shape, {}, {}, seen * best_rotation(shape, centred(obs.world)), obs.centre.z(),
              noise};
  for (int k = 0; k < kPalm; ++k) {
    const auto& p = obs.px[static_cast<std::size_t>(k)];
    const Vec3 r = camera.optical(p.x(), p.y(), 1.0);
    const Vec3 rx = camera.optical(p.x() + 1, p.y(), 1.0), ry = camera.optical(p.x(), p.y() + 1, 1.0);
    ev.ray[k] = r.head<2>();
    ev.pixel[k] = 0.5 * ((rx - r).head<2>().norm() + (ry - r).head<2>().norm());
    if (!r.allFinite() || !(ev.pixel[k] > 0)) return std::nullopt;
  }
  const double c2 = o.robust_sigmas * o.robust_sigmas;
  Residuals e, w;
  Jacobian j;
  // Gauss-Newton from MediaPipe's view and from that view's mirror image, the palm tilted the other
  // way about the line of sight: a near-planar palm seen in an image has two poses that fit it
  // almost equally (the planar pose ambiguity), and a single start ends in whichever basin it began
  // in. The lower robust cost wins: the depth and the image decide, not the start.
  PalmPose pose;
  double best = std::numeric_limits<double>::infinity();
  for (const Mat3& start : {ev.prior, mirrored_tilt(ev.prior, shape, obs.centre)}) {
    const auto fitted = gauss_newton(ev, start, o, c2);
    if (fitted && fitted->second < best) best = fitted->second, pose = fitted->first;
  }
  if (!std::isfinite(best)) return std::nullopt;
  // Re-orthonormalize what the steps accumulated.
  pose.rotation = Quat(pose.rotation).normalized().toRotationMatrix();
  if (components) {
    linearize(ev, pose.rotation, pose.centre, pose.scale, e, j);
    w = cauchy_weights(e, c2);
    const Eigen::Matrix<double, kParams, kParams> inverse = (j.transpose() * w.asDiagonal() * j).inverse();
    for (int i = 0; i < 3 * kPalm; ++i) {
      const bool depth = i >= 2 * kPalm;
      if (depth && !obs.depth[static_cast<std::size_t>(i - 2 * kPalm)]) continue;
      const double hat = w[i] * j.row(i) * inverse * j.row(i).transpose();
      (depth ? components->depth_sq : components->pixel_sq) += w[i] * e[i] * e[i];
      (depth ? components->depth_redundancy : components->pixel_redundancy) += w[i] - hat;
    }
    for (int i = 3 * kPalm; i < 3 * kPalm + 3; ++i) {
      components->view_sq += w[i] * e[i] * e[i];
      components->view_redundancy += w[i] - w[i] * j.row(i) * inverse * j.row(i).transpose();
    }
  }
  return pose;
}

}  // namespace

std::optional<PalmPose> fit_palm(const PalmObservation& obs, const PalmPoints& shape, const CameraModel& camera,
                                 const PalmNoise& noise, const PalmFitOptions& o) {
  return fit_palm_detail(obs, shape, camera, noise, o, nullptr);
}

namespace {

// Where the evidence puts each palm landmark in one frame, in the shape's own frame: the fitted
// shape's point moved toward the point its pixel and depth give, each coordinate by the two
// scatters (MediaPipe's shape against the depth along the line of sight, against the image across
// it). With a depth image that is good to millimetres this is the depth's palm; with a noisy one,
// MediaPipe's.
PalmPoints evidence_palm(const PalmObservation& obs, const PalmPose& pose, const PalmPoints& shape, const CameraModel& camera,
                         const PalmNoise& noise, double robust_sigmas) {
  const PalmPoints x = pose.points(shape);
  const double c2 = robust_sigmas * robust_sigmas;
  PalmPoints out;
  for (int k = 0; k < kPalm; ++k) {
    const double ws = 1 / (noise.shape * noise.shape);
    const auto& p = obs.px[static_cast<std::size_t>(k)];
    const Vec3 r = camera.optical(p.x(), p.y(), 1.0);
    const double pixel = (camera.optical(p.x() + 1, p.y(), 1.0) - r).head<2>().norm();
    Vec3 f = x[k];
    if (const auto& d = obs.depth[static_cast<std::size_t>(k)]) {
      const double e = (*d - x[k].z()) / noise.depth;
      const double wd = 1 / (noise.depth * noise.depth) / (1 + e * e / c2);
      f.z() = (ws * x[k].z() + wd * *d) / (ws + wd);
    }
    const double lateral = noise.pixel * pixel * f.z();
    const Eigen::Vector2d on_ray = r.head<2>() * f.z();
    const double e = (on_ray - x[k].head<2>()).norm() / lateral;
    const double wl = 1 / (lateral * lateral) / (1 + e * e / c2);
    f.head<2>() = (ws * x[k].head<2>() + wl * on_ray) / (ws + wl);
    out[k] = pose.rotation.transpose() * (f - pose.centre) / pose.scale;
  }
  return out;
}

double rms_size(const PalmPoints& p) {
  double sum = 0;
  for (const Vec3& v : p) sum += v.squaredNorm();
  return std::sqrt(sum / kPalm);
}

}  // namespace

PalmTrack fit_palm_track(const std::vector<std::optional<PalmObservation>>& frames, const CameraModel& camera,
                         const PalmFitOptions& o) {
  PalmTrack out;
  out.poses.assign(frames.size(), std::nullopt);
  std::vector<PalmPoints> palms;
  for (const auto& f : frames)
    if (f) palms.push_back(centred(f->world));
  if (palms.empty()) return out;
  const PalmPoints mediapipe = palm_shape(palms);
  out.shape = mediapipe;
  // Neutral starts (the result does not depend on them: docs/hand-3d.md). The first rounds
  // measure each evidence's scatter about the last round's fit; the later ones move the shape to
  // where the evidence puts the palm (the median over the frames); the last fits every frame.
  out.noise = {2.0, 0.01, 0.005, o.prior_sigma};
  const int rounds = o.noise_rounds + o.shape_rounds;
  for (int round = 0; round <= rounds; ++round) {
    Components sum;
    std::vector<double> shapes;
    std::vector<PalmPoints> evidence;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      Components c;
      out.poses[i] = frames[i] ? fit_palm_detail(*frames[i], out.shape, camera, out.noise, o, &c) : std::nullopt;
      if (!out.poses[i] || round == rounds) continue;
      const PalmObservation& f = *frames[i];
      if (round >= o.noise_rounds) {
        evidence.push_back(evidence_palm(f, *out.poses[i], out.shape, camera, out.noise, o.robust_sigmas));
        continue;
      }
      sum.pixel_sq += c.pixel_sq, sum.pixel_redundancy += c.pixel_redundancy;
      sum.depth_sq += c.depth_sq, sum.depth_redundancy += c.depth_redundancy;
      sum.view_sq += c.view_sq, sum.view_redundancy += c.view_redundancy;
      const PalmPoints w = centred(f.world);
      const Mat3 align = best_rotation(w, out.shape);
      for (int k = 0; k < kPalm; ++k) {
        const Vec3 ds = align * w[k] - out.shape[k];
        for (int a = 0; a < 3; ++a) shapes.push_back(std::abs(ds[a]));
      }
    }
    if (round == rounds) break;
    if (round < o.noise_rounds) {
      if (sum.pixel_redundancy > 0)
        out.noise.pixel = std::max(o.min_pixel_sigma, out.noise.pixel * std::sqrt(sum.pixel_sq / sum.pixel_redundancy));
      // No depth at any palm landmark: the depth has nothing to say about the tilt.
      out.noise.depth = sum.depth_redundancy > 0
                            ? std::max(o.min_depth_sigma, out.noise.depth * std::sqrt(sum.depth_sq / sum.depth_redundancy))
                            : 1.0;
      out.noise.shape = std::max(o.min_depth_sigma, robust_scale(shapes));
      if (sum.view_redundancy > 0)
        out.noise.view = std::clamp(out.noise.view * std::sqrt(sum.view_sq / sum.view_redundancy), o.min_view_sigma, o.max_view_sigma);
    } else if (!evidence.empty()) {
      PalmPoints next = palm_shape(evidence);
      const double k = rms_size(mediapipe) / rms_size(next);  // the pose's scale carries the size
      for (Vec3& v : next) v *= k;
      out.shape = next;
    }
  }
  return out;
}

}  // namespace mimic
