#include "learn/extraction/extraction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "learn/features/track/gap_filling.hpp"
#include "learn/features/hand/hand_features.hpp"
#include "learn/features/track/mean_filter.hpp"
#include "learn/features/hand/palm_fit.hpp"
#include "learn/features/hand/palm_side.hpp"
#include "learn/recording/read_ahead.hpp"
#include "learn/features/track/track_jitter.hpp"
#include "learn/features/track/track_plausibility.hpp"

namespace mimic {
namespace {

using recording::HandChoice;

// The hands the followed one may be in this frame: those of the chosen side; when none has the
// chosen label and exactly one hand is in view, that one (handedness of a lone hand flickers: a
// hand seen from the back resembles the other hand seen from the palm).
std::vector<const HandLandmarks*> candidates(const HandsResult& r, HandChoice choice) {
  std::vector<const HandLandmarks*> out;
  for (const auto& h : r.hands) {
    if (choice == HandChoice::left && h.anatomical != "left") continue;
    if (choice == HandChoice::right && h.anatomical != "right") continue;
    out.push_back(&h);
  }
  if (out.empty() && r.hands.size() == 1) out.push_back(&r.hands[0]);
  return out;
}

HandObservation observation(const HandLandmarks& h, int width, int height) {
  HandObservation o;
  for (int i = 0; i < 21; ++i) o.px[i] = {h.image[i].x() * width, h.image[i].y() * height};
  o.world.emplace(h.world);
  return o;
}

// What one frame gave, kept for the second pass: the followed hand and the depths at its pixels.
struct FrameRecord {
  double t = 0;
  std::optional<HandObservation> hand;
  SkinDepths skin;
  std::optional<double> thumb_tip_depth, index_tip_depth;  // for the depth measure of the grasp
  std::optional<double> largest_group_scale;  // of the first pass's fit, with world landmarks
};

// The sample of one frame's fitted hand, in the base frame, before the track-level checks.
HandSample frame_sample(const FrameRecord& r, const HandFit& fit, const CameraModel& camera, const ExtractionOptions& o,
                        const std::optional<PalmPose>& palm, const PalmPoints& shape) {
  HandJoints joints;
  for (int i = 0; i < 21; ++i) joints[i] = camera.base_from_optical(fit.joints[i]);
  HandSample s = hand_sample(r.t, joints, o.orientation_feature);
  // The palm feature from the rigid palm fitted through the camera (palm_fit.hpp); without world
  // landmarks (2D landmarks given by the recording), from the joints lifted by depth.
  if (palm && o.orientation_feature == OrientationFeature::palm) {
    const PalmPoints x = palm->points(shape);
    if (const auto q = palm_orientation(camera.base_from_optical(x[kPalmWrist]), camera.base_from_optical(x[kPalmIndexMcp]),
                                        camera.base_from_optical(x[kPalmPinkyMcp]))) {
      s.hand = *q;
      s.euler = euler_from_quat(*q);
    } else {
      s.valid = false;
    }
  }
  s.wrist = camera.base_from_optical(fit.visible_wrist);
  s.landmarks = joints;
  s.landmarks_agreed = fit.agreed;
  s.hand_scale = fit.scale;
  const HandObservation& obs = *r.hand;
  // The whole hand's closure (docs/grasp.md): the mean of two readings of the same fingers whose
  // errors differ, MediaPipe's metric hand (a finger hidden behind the held object is guessed,
  // often straighter than it is) and the 3D hand placed by depth (a hidden finger sits where the
  // object's surface in front of it is: more curled). The thumb-index distance in MediaPipe's
  // metric hand (the shape measure); with the depth measure, or without world landmarks, by depth.
  if (obs.world) s.hand_opening = 0.5 * (hand_opening(*obs.world) + hand_opening(joints));
  if (o.grasp_measure != GraspMeasure::depth && obs.world) {
    s.thumb_index = ((*obs.world)[landmark::thumb_tip] - (*obs.world)[landmark::index_tip]).norm();
  } else {
    // The paper's: each tip where the depth image puts it (the fitted joint where it has none).
    auto tip = [&](int i, const std::optional<double>& d) {
      return d ? camera.to_base(obs.px[i].x(), obs.px[i].y(), *d + below_skin(i)) : joints[i];
    };
    s.thumb_index = (tip(landmark::thumb_tip, r.thumb_tip_depth) - tip(landmark::index_tip, r.index_tip_depth)).norm();
  }
  return s;
}

// The palm's evidence in one frame: its image landmarks, MediaPipe's metric palm, the depth of
// each joint (the skin the camera sees plus how deep the joint lies below it), and where the
// placement by depth put the metric palm.
PalmObservation palm_observation(const HandObservation& hand, const SkinDepths& skin, const HandFit& fit) {
  PalmObservation p;
  Vec3 centroid = Vec3::Zero();
  for (std::size_t k = 0; k < kPalmLandmarks.size(); ++k) {
    const int i = kPalmLandmarks[k];
    p.px[k] = hand.px[i];
    p.world[k] = (*hand.world)[i];
    centroid += p.world[k] / static_cast<double>(kPalmLandmarks.size());
    if (skin[i]) p.depth[k] = *skin[i] + below_skin(i);
  }
  p.centre = fit.origin + fit.scale * centroid;
  p.scale = fit.scale;
  return p;
}

}  // namespace

ExtractionOptions ExtractionOptions::from(const LearnParams& p) {
  ExtractionOptions o;
  o.orientation_feature = p.orientation_feature.value_or(LearnParams::kDefaultOrientationFeature);
  o.grasp_measure = p.grasp_measure_or_default();
  o.grasp = GraspOptions::from(p);
  o.filter_window = p.filter_window;
  o.max_gap = p.max_gap;
  o.max_hand_speed = p.max_hand_speed;
  o.max_hand_angular_speed = p.max_hand_angular_speed;
  return o;
}

nlohmann::json QualityReport::to_json() const {
  return {{"source", layout},
          {"frames_total", frames_total},
          {"frames_with_hand", frames_with_hand},
          {"frames_with_depth", frames_with_depth},
          {"frames_kept", frames_kept},
          {"rejected", {{"too_fast", rejected_too_fast}, {"not_hand_shaped", rejected_not_hand_shaped}}},
          {"landmarks_agreed", {{"mean", landmarks_agreed_mean}, {"min", landmarks_agreed_min}}},
          {"palm_detector_runs", palm_detector_runs},
          {"longest_gap", longest_gap},
          {"jitter_mm", {{"raw", jitter_raw_mm}, {"filtered", jitter_filtered_mm}}},
          {"orientation_jitter_deg", {{"raw", {{"median", turn_raw_deg.median}, {"max", turn_raw_deg.max}}},
                                      {"filtered", {{"median", turn_filtered_deg.median}, {"max", turn_filtered_deg.max}}}}},
          {"orientation_gaps", orientation_gaps},
          {"palm_turned", palm_turned},
          {"palm_fit", {{"pixel_sigma", palm_pixel_sigma}, {"depth_sigma_mm", palm_depth_sigma_mm},
                        {"shape_sigma_mm", palm_shape_sigma_mm}, {"view_sigma_deg", palm_view_sigma_deg}}},
          {"grasp", {{"measure", grasp_measure},
                     {"threshold", grasp_threshold_auto ? nlohmann::json("auto") : nlohmann::json(grasp_close_below)},
                     {"close_below", grasp_close_below},
                     {"open_above", grasp_open_above},
                     {"closes", grasp_closes}}},
          {"duration", duration}};
}

std::unique_ptr<hands::HandLandmarker> make_landmarker(const recording::FrameSource& source,
                                                       std::shared_ptr<const hands::HandModels> models,
                                                       int threads) {
  if (!source.info().landmarks.empty()) return nullptr;
  hands::HandLandmarkerOptions lo;
  lo.threads = threads;
  lo.max_hands = 2;
  lo.search_every = kSecondHandSearchEvery;
  lo.search_in_background = true;
  return std::make_unique<hands::HandLandmarker>(std::move(models), lo);
}

ExtractionResult extract_hand_track(recording::FrameSource& input, hands::HandLandmarker* landmarker,
                                    const ExtractionOptions& o,
                                    const std::function<void(std::size_t, std::size_t)>& progress) {
  recording::ReadAhead source(input);  // the next frames decode while the models run on this one
  QualityReport report;
  report.layout = source.info().layout;
  const bool given = !source.info().landmarks.empty();
  if (!given && !landmarker) throw std::logic_error("extract_hand_track: no landmarker and no landmarks in the recording");
  const HandChoice choice = o.hand.value_or(source.info().hand);

  HandTrack track;
  track.orientation_feature = o.orientation_feature;
  // The closure and shape measures need MediaPipe's world landmarks; 2D landmarks given by a
  // recording have none.
  track.grasp_measure = given ? GraspMeasure::depth : o.grasp_measure;

  // Pass 1, frame by frame: the followed hand (nearest the previous one in 3D) and its depths.
  std::vector<FrameRecord> frames;
  std::optional<Vec3> last_wrist;  // optical frame, of the last frame with a fitted hand
  recording::RgbdFrame frame;
  while (source.next(frame)) {
    const auto& info = source.info();
    ++report.frames_total;
    FrameRecord rec;
    rec.t = frame.t;
    const auto depth = frame.depth.view(info.metres_per_unit);
    std::vector<HandObservation> seen;
    if (given) {
      if (const auto& g = info.landmarks.at(frame.index)) {
        seen.emplace_back();
        seen.back().px = *g;
      }
    } else {
      const auto r = landmarker->track(frame.color.view());
      report.palm_detector_runs += r.palm_detector_ran;
      auto hands = candidates(r, choice);
      // Largest first: with no earlier hand to follow, the largest is the one.
      std::stable_sort(hands.begin(), hands.end(), [](const HandLandmarks* a, const HandLandmarks* b) {
        return a->roi.width * a->roi.height > b->roi.width * b->roi.height;
      });
      for (const HandLandmarks* h : hands) seen.push_back(observation(*h, r.width, r.height));
    }
    if (!seen.empty()) ++report.frames_with_hand;
    const std::optional<Vec3> previous = last_wrist;
    std::optional<double> best_distance;
    for (const HandObservation& obs : seen) {
      const SkinDepths skin = skin_depths(obs, depth, o.fit);
      const auto fit = fit_hand(obs, skin, info.camera, o.fit);
      if (!rec.hand) rec.hand = obs, rec.skin = skin;  // the largest, when none has depth
      if (!fit) continue;
      const double d = previous ? (fit->visible_wrist - *previous).norm() : 0;
      if (!best_distance || d < *best_distance) {
        rec.hand = obs, rec.skin = skin, best_distance = d, last_wrist = fit->visible_wrist;
        rec.largest_group_scale = obs.world ? std::optional(fit->scale) : std::nullopt;
      }
      if (!previous) break;  // nothing to follow yet: the largest hand with depth
    }
    if (rec.hand) {
      const auto& px = rec.hand->px;
      rec.thumb_tip_depth = robust_depth(depth, px[landmark::thumb_tip].x(), px[landmark::thumb_tip].y(), o.fingertip_depth);
      rec.index_tip_depth = robust_depth(depth, px[landmark::index_tip].x(), px[landmark::index_tip].y(), o.fingertip_depth);
    }
    frames.push_back(std::move(rec));
    if (progress) progress(report.frames_total, info.frames);
  }

  // Pass 2: the hand's size over the demonstration (the median scale of the largest groups),
  // then each frame's fit with the group whose scale is nearest it.
  const CameraModel& camera = source.info().camera;
  std::vector<double> scales;
  for (const FrameRecord& r : frames)
    if (r.largest_group_scale) scales.push_back(*r.largest_group_scale);
  std::optional<double> expected_scale;
  if (!scales.empty()) {
    std::nth_element(scales.begin(), scales.begin() + static_cast<long>(scales.size() / 2), scales.end());
    expected_scale = scales[scales.size() / 2];
  }
  std::vector<std::optional<HandFit>> fits;
  std::vector<std::optional<PalmObservation>> palms;
  for (const FrameRecord& r : frames) {
    fits.push_back(r.hand ? fit_hand(*r.hand, r.skin, camera, o.fit, expected_scale) : std::nullopt);
    palms.push_back(fits.back() && r.hand->world ? std::optional(palm_observation(*r.hand, r.skin, *fits.back()))
                                                  : std::nullopt);
  }
  const PalmTrack palm = fit_palm_track(palms, camera);
  if (std::any_of(palm.poses.begin(), palm.poses.end(), [](const auto& p) { return p.has_value(); })) {
    report.palm_pixel_sigma = palm.noise.pixel;
    report.palm_depth_sigma_mm = palm.noise.depth * 1000;
    report.palm_shape_sigma_mm = palm.noise.shape * 1000;
    report.palm_view_sigma_deg = palm.noise.view * 180 / std::numbers::pi;
  }
  long agreed_sum = 0;
  report.landmarks_agreed_min = 21;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameRecord& r = frames[i];
    HandSample gap;
    gap.t = r.t;
    gap.gap = r.hand ? GapReason::no_depth : GapReason::no_hand;
    const auto& fit = fits[i];
    HandSample s = fit ? frame_sample(r, *fit, camera, o, palm.poses[i], palm.shape) : gap;
    if (fit && !s.valid) s = gap;  // a degenerate palm plane
    if (s.valid) {
      ++report.frames_with_depth;
      agreed_sum += s.landmarks_agreed;
      report.landmarks_agreed_min = std::min(report.landmarks_agreed_min, s.landmarks_agreed);
    }
    track.samples.push_back(s);
  }
  // The back of the hand away from where the fingers bend (a left hand, or one MediaPipe read as
  // its mirror image, has the palm frame's z out of the palm): before any check compares turns.
  if (o.orientation_feature == OrientationFeature::palm) report.palm_turned = face_back_of_hand_away_from_fingers(track);
  if (report.frames_with_depth == 0) report.landmarks_agreed_min = 0;
  else report.landmarks_agreed_mean = static_cast<double>(agreed_sum) / static_cast<double>(report.frames_with_depth);

  if (report.frames_total == 0) throw ExtractionError("the recording has no frames", report);
  PlausibilityOptions plausible;
  plausible.max_speed = o.max_hand_speed;
  plausible.max_angular_speed = o.max_hand_angular_speed;
  plausible.max_gap = o.max_gap;
  const PlausibilityReport rejected = reject_implausible(track, plausible);
  report.rejected_too_fast = rejected.too_fast;
  report.rejected_not_hand_shaped = rejected.not_hand_shaped;
  report.orientation_gaps = rejected.turned_too_fast;
  for (const auto& s : track.samples) report.frames_kept += s.valid;
  if (report.frames_kept < 2)
    throw ExtractionError("no usable hand: a hand with depth is seen in " + std::to_string(report.frames_kept) + " of " +
                              std::to_string(report.frames_total) + " frames",
                          report);
  try {
    const auto gaps = fill_gaps(track, o.max_gap);
    report.longest_gap = gaps.longest_gap;
  } catch (const InputError& e) {
    throw ExtractionError(std::string("no usable hand: ") + e.what(), report);
  }
  const GraspSchedule grasp = apply_grasp_schedule(track, o.grasp);
  report.grasp_measure = to_string(track.grasp_measure);
  report.grasp_close_below = grasp.close_below;
  report.grasp_open_above = grasp.open_above;
  report.grasp_threshold_auto = grasp.automatic;
  for (std::size_t i = 1; i < grasp.closed.size(); ++i) report.grasp_closes += grasp.closed[i] && !grasp.closed[i - 1];
  unwrap_euler(track);
  const HandTrack raw = track;
  if (const int k = o.filter_window.value_or(default_track_filter_window(frame_period(track))); k > 1)
    track = smooth_track(track, k);
  report.jitter_raw_mm = wrist_jitter_mm(raw, raw);
  report.jitter_filtered_mm = wrist_jitter_mm(track, raw);
  report.turn_raw_deg = turn_stats(raw);
  report.turn_filtered_deg = turn_stats(track);
  report.duration = track.samples.back().t - track.samples.front().t;
  return {std::move(track), report, raw};
}

}  // namespace mimic
