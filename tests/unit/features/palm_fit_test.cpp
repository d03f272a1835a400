// The palm's orientation: its rigid shape fitted through the camera to the image's landmarks, the
// depth and MediaPipe's own 3D view, each weighted by its measured scatter (palm_fit.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "learn/features/hand/palm_fit.hpp"

using namespace mimic;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A right palm, metres, hand frame (x toward the fingers, y toward the thumb): the wrist and the
// four knuckles, the ring and little ones a little lower (the palm's arch).
PalmPoints true_palm() {
  return {Vec3(0, 0, 0), Vec3(0.086, 0.025, 0), Vec3(0.090, 0.005, 0.002), Vec3(0.085, -0.015, -0.003),
          Vec3(0.076, -0.033, -0.008)};
}

PalmPoints centred_palm() {
  PalmPoints p = true_palm();
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : p) c += v / 5;
  for (Vec3& v : p) v -= c;
  return p;
}

CameraModel camera() {
  PinholeCamera c;
  c.fx = c.fy = 574, c.cx = 319.5, c.cy = 239.5, c.width = 640, c.height = 480;
  CameraModel m;
  m.intrinsics = c;
  return m;
}

Mat3 random_rotation(std::mt19937& rng, double max_angle) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> a(0, max_angle);
  return Eigen::AngleAxisd(a(rng), Vec3(n(rng), n(rng), n(rng)).normalized()).toRotationMatrix();
}

struct Noise {
  double pixels = 1.0;        // image landmarks, sigma
  double depth = 0.003;       // m, sigma
  double wall_share = 0;      // share of depth readings 60 cm behind the hand
  double view_error = 10;     // deg: MediaPipe's own 3D view turned this far off, about a random axis
  int wrong_landmark = -1;    // a palm landmark this many pixels off in every frame
  double wrong_pixels = 0;
  int mirrored_every = 0;     // every n-th frame, MediaPipe's view is the mirror tilt
};

struct Demo {
  std::vector<std::optional<PalmObservation>> frames;
  std::vector<Mat3> truth;  // the palm's rotation (hand frame -> optical frame)
};

// Frames of a palm 1.1-1.3 m away, up to 0.3 m off the optical axis (20 degrees), turned up to
// 50 degrees from facing the camera. MediaPipe's metric palm is the true one as the landmark model
// sees it: in the axes of a camera looking along the line of sight, turned by its view error.
Demo demo(const Noise& noise, unsigned seed = 7, int n = 40) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  std::uniform_real_distribution<double> lateral(-0.3, 0.3), far(1.1, 1.3), share(0, 1);
  const CameraModel cam = camera();
  const auto& pin = std::get<PinholeCamera>(cam.intrinsics);
  const PalmPoints palm = true_palm();
  // Palm facing the camera: the hand's z (out of the back of the hand) toward the camera (-z).
  const Mat3 facing = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  Demo d;
  for (int f = 0; f < n; ++f) {
    const Mat3 r = facing * random_rotation(rng, 50 * kDeg);
    const Vec3 centre(lateral(rng), lateral(rng) * 0.7, far(rng));
    PalmObservation o;
    const Mat3 seen = Quat::FromTwoVectors(Vec3::UnitZ(), centre.normalized()).toRotationMatrix();
    Mat3 view = random_rotation(rng, noise.view_error * kDeg);
    if (noise.mirrored_every && f % noise.mirrored_every == 0) {
      // The palm's normal reflected about the line of sight: the other tilt its outline allows.
      const Vec3 normal = r.col(2), line = centre.normalized();
      view = Quat::FromTwoVectors(normal, 2 * normal.dot(line) * line - normal).toRotationMatrix() * view;
    }
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : palm) centroid += p / 5;
    for (std::size_t k = 0; k < palm.size(); ++k) {
      const Vec3 x = centre + r * (palm[k] - centroid);
      o.px[k] = pin.project(x) + Eigen::Vector2d(unit(rng), unit(rng)) * noise.pixels;
      if (static_cast<int>(k) == noise.wrong_landmark) o.px[k].x() += noise.wrong_pixels;
      o.depth[k] = x.z() + unit(rng) * noise.depth + (share(rng) < noise.wall_share ? 0.6 : 0.0);
      o.world[k] = seen.transpose() * view * r * (palm[k] - centroid) + Vec3(unit(rng), unit(rng), unit(rng)) * 0.002;
    }
    o.centre = centre + Vec3(unit(rng), unit(rng), unit(rng)) * 0.01;  // the placement by depth, roughly
    o.scale = 1;
    d.frames.push_back(o);
    d.truth.push_back(r);
  }
  return d;
}

double angle_deg(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg; }

struct Errors {
  double mean = 0, max = 0;
};

// The fitted shape's frame against the truth, after the one constant rotation between the
// shape's axes and the true palm's (the shape is the demonstration's own).
Errors errors(const PalmTrack& fit, const Demo& d) {
  std::vector<Mat3> offsets;
  for (std::size_t i = 0; i < d.truth.size(); ++i)
    if (fit.poses[i]) offsets.push_back(d.truth[i].transpose() * fit.poses[i]->rotation);
  Quat mean = Quat(offsets.front());
  Vec3 r = Vec3::Zero();
  for (int step = 0; step < 5; ++step) {
    r.setZero();
    for (const Mat3& o : offsets) {
      const Eigen::AngleAxisd aa(mean.toRotationMatrix().transpose() * o);
      r += aa.angle() * aa.axis() / static_cast<double>(offsets.size());
    }
    mean = mean * Quat(Eigen::AngleAxisd(r.norm(), r.norm() > 0 ? Vec3(r.normalized()) : Vec3::UnitX()));
  }
  Errors e;
  int n = 0;
  for (std::size_t i = 0; i < d.truth.size(); ++i) {
    if (!fit.poses[i]) continue;
    const double a = angle_deg(d.truth[i] * mean.toRotationMatrix(), fit.poses[i]->rotation);
    e.mean += a, e.max = std::max(e.max, a), ++n;
  }
  e.mean /= n;
  return e;
}

}  // namespace

TEST(PalmFit, BestRotationRecoversAKnownRotation) {
  std::mt19937 rng(3);
  const Mat3 r = random_rotation(rng, 2.5);
  const PalmPoints a = centred_palm();
  PalmPoints b;
  for (std::size_t k = 0; k < a.size(); ++k) b[k] = r * a[k];
  EXPECT_LT(angle_deg(best_rotation(a, b), r), 1e-9);
}

TEST(PalmFit, TheShapeIsTheMedianPalmAMisshapenFrameDoesNotBendIt) {
  std::mt19937 rng(5);
  std::vector<PalmPoints> palms;
  for (int f = 0; f < 9; ++f) {
    const Mat3 r = random_rotation(rng, 3.0);
    PalmPoints p;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = r * true_palm()[k] + Vec3(0.3, -0.1, 1.0);
    if (f == 4) p[1] *= 2;  // one frame's index knuckle far off
    palms.push_back(p);
  }
  const PalmPoints shape = palm_shape(palms);
  const PalmPoints truth = centred_palm();
  const Mat3 align = best_rotation(truth, shape);
  for (std::size_t k = 0; k < shape.size(); ++k) EXPECT_LT((align * truth[k] - shape[k]).norm(), 1e-9) << k;
}

TEST(PalmFit, RecoversTheRotationThroughTheCameraWhereMediaPipesOwnViewIsOff) {
  const Demo d = demo({});
  const PalmTrack fit = fit_palm_track(d.frames, camera());
  const Errors e = errors(fit, d);
  // 1 px in the image and 3 mm of depth on a palm 40 px and 9 cm across: a few degrees.
  EXPECT_LT(e.mean, 4.5);
  EXPECT_LT(e.max, 10.0);
  // MediaPipe's palm taken as if in the camera's axes (the line of sight ignored) and with its
  // own 10 degree errors: several times further off.
  double mediapipe = 0;
  for (std::size_t i = 0; i < d.truth.size(); ++i)
    mediapipe += angle_deg(d.truth[i], best_rotation(centred_palm(), d.frames[i]->world)) / static_cast<double>(d.truth.size());
  EXPECT_GT(mediapipe, 2.5 * e.mean);
  // The scatters it measured are the ones it was given: each evidence's residuals over their
  // redundancy (the fit absorbs some of them; a plain scatter would read 0.6 px and 1.3 mm).
  EXPECT_NEAR(fit.noise.pixel, 1.0, 0.2);
  EXPECT_NEAR(fit.noise.depth, 0.003, 0.0006);
  EXPECT_GT(fit.noise.view, 2 * kDeg);
}

TEST(PalmFit, DepthThatReadsTheWallOrIsCentimetresOffCountsForLittle) {
  Noise noise;
  noise.depth = 0.03;
  noise.wall_share = 0.3;
  const Demo d = demo(noise);
  const PalmTrack fit = fit_palm_track(d.frames, camera());
  EXPECT_GT(fit.noise.depth, 0.015);  // measured: the depth's scatter is centimetres
  const Errors e = errors(fit, d);
  EXPECT_LT(e.mean, 7.0);  // the image and MediaPipe's view carry it
  EXPECT_LT(e.max, 15.0);
}

TEST(PalmFit, CleanDepthSteersTheTiltWhereMediaPipesViewIsWrong) {
  Noise noise;
  noise.depth = 0.001;
  noise.view_error = 25;  // MediaPipe's 3D palm far off
  const Demo d = demo(noise);
  const PalmTrack fit = fit_palm_track(d.frames, camera());
  EXPECT_LT(fit.noise.depth, 0.0015);
  const Errors e = errors(fit, d);
  EXPECT_LT(e.mean, 3.5);
  EXPECT_LT(e.max, 8.0);
}

TEST(PalmFit, ALandmarkOffInTheImageIsOutvoted) {
  Noise noise;
  noise.wrong_landmark = 4;  // the little finger's knuckle, 12 px off in every frame
  noise.wrong_pixels = 12;
  const Demo d = demo(noise);
  const Errors e = errors(fit_palm_track(d.frames, camera()), d);
  EXPECT_LT(e.mean, 5.5);
  EXPECT_LT(e.max, 12.0);
}

TEST(PalmFit, AViewMediaPipeMirroredIsPulledBackByTheImageAndTheDepth) {
  Noise noise;
  noise.mirrored_every = 4;  // a quarter of the frames: MediaPipe's palm tilted the other way
  const Demo d = demo(noise);
  const Errors e = errors(fit_palm_track(d.frames, camera()), d);
  EXPECT_LT(e.mean, 5.5);
  EXPECT_LT(e.max, 14.0);  // a mirrored tilt kept would be tens of degrees off
}

TEST(PalmFit, FramesWithoutAnObservationHaveNoPose) {
  Demo d = demo({}, 11, 6);
  d.frames[2].reset();
  const PalmTrack fit = fit_palm_track(d.frames, camera());
  ASSERT_EQ(fit.poses.size(), 6u);
  EXPECT_FALSE(fit.poses[2]);
  EXPECT_TRUE(fit.poses[3]);
  EXPECT_TRUE(fit_palm_track({}, camera()).poses.empty());
}
