#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "core/csv/demonstration_csv.hpp"
#include "core/csv/trajectory_writer.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
std::string error_field(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "none";
}
}  // namespace

TEST(JsonCodec, SkillRoundTripIsExact) {
  LearnParams p;
  p.orientation = OrientationMode::dmp;
  const Skill s = learn_skill(fixtures::smooth_demo(), p);
  const Json j = to_json(s);
  EXPECT_EQ(j["kind"], "skill");
  EXPECT_EQ(j["schema_version"], 1);
  const Skill back = skill_from_json(Json::parse(j.dump()));
  EXPECT_EQ(to_json(back).dump(), j.dump());
  // The same trajectories, bit for bit.
  const Trajectory a = rollout(SkillModel(s), {}), b = rollout(SkillModel(back), {});
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
}

TEST(JsonCodec, SkillQuaternionsAreWxyz) {
  Skill s = learn_skill(fixtures::smooth_demo(), {});
  const Json j = to_json(s);
  const Quat q = s.start_orientation;
  EXPECT_DOUBLE_EQ(j["orientation"]["start"][0].get<double>(), q.w());
  EXPECT_DOUBLE_EQ(j["orientation"]["start"][1].get<double>(), q.x());
}

TEST(JsonCodec, ReadersNameTheField) {
  const Json skill = to_json(learn_skill(fixtures::smooth_demo(), {}));
  EXPECT_EQ(error_field([&] { Json j = skill; j["kind"] = "track"; skill_from_json(j); }), "kind");
  EXPECT_EQ(error_field([&] { Json j = skill; j["schema_version"] = 2; skill_from_json(j); }),
            "schema_version");
  EXPECT_EQ(error_field([&] { Json j = skill; j["position"]["goal"] = {1, 2}; skill_from_json(j); }),
            "position.goal");
  EXPECT_EQ(error_field([&] { Json j = skill; j["position"]["weights"][1][3] = "x"; skill_from_json(j); }),
            "position.weights[1][3]");
  EXPECT_EQ(error_field([&] { Json j = skill; j.erase("tau"); skill_from_json(j); }), "tau");
  EXPECT_EQ(error_field([&] { Json j = skill; j["params"]["bases"] = 7; skill_from_json(j); }),
            "position.weights[0]");
  EXPECT_EQ(error_field([&] { Json j = skill; j["orientation"]["start"] = {0, 0, 0, 0}; skill_from_json(j); }),
            "orientation.start");
}

TEST(JsonCodec, HandTrackRoundTripAndMonotonicTime) {
  HandTrack t;
  for (int i = 0; i < 4; ++i) {
    HandSample s;
    s.t = i * 0.033;
    s.valid = i != 2;
    s.wrist = Vec3(0.1 * i, 0.2, 0.3);
    s.hand = quat_z(0.1 * i);
    s.euler = euler_from_quat(s.hand);
    s.thumb_index = 0.05 * i;
    s.grasp = i > 1;
    t.samples.push_back(s);
  }
  const Json j = to_json(t);
  EXPECT_EQ(to_json(hand_track_from_json(j)).dump(), j.dump());
  Json bad = j;
  bad["samples"][3]["t"] = 0.0;
  EXPECT_EQ(error_field([&] { hand_track_from_json(bad); }), "samples[3].t");
}

TEST(JsonCodec, HandTrackVersion2CarriesLandmarksGapReasonsAndTheGraspSchedule) {
  HandTrack t;
  t.grasp_measure = GraspMeasure::shape;
  t.grasp_threshold_auto = true;
  t.grasp_threshold = 0.054, t.grasp_release_threshold = 0.059;
  for (int i = 0; i < 3; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = i != 1;
    s.interpolated = i == 1;
    s.gap = i == 1 ? GapReason::too_fast : GapReason::none;
    s.landmarks.emplace();
    for (int k = 0; k < 21; ++k) (*s.landmarks)[k] = Vec3(0.01 * k, 0.02 * i, 1.0);
    s.landmarks_agreed = 14;
    s.hand_scale = 0.95;
    t.samples.push_back(s);
  }
  HandSample gap;
  gap.t = 0.3;
  gap.gap = GapReason::no_depth;
  t.samples.push_back(gap);
  const Json j = to_json(t);
  EXPECT_EQ(j["schema_version"], 2);
  EXPECT_EQ(j["grasp_threshold"], "auto");
  EXPECT_EQ(j["samples"][1]["gap"], "too_fast");
  EXPECT_EQ(j["samples"][3]["gap"], "no_depth");
  const HandTrack back = hand_track_from_json(j);
  EXPECT_EQ(to_json(back).dump(), j.dump());
  EXPECT_DOUBLE_EQ(back.grasp_release_threshold, 0.059);
  EXPECT_DOUBLE_EQ((*back.samples[2].landmarks)[20].x(), 0.2);
  Json short_hand = j;
  short_hand["samples"][0]["landmarks"].erase(0);
  EXPECT_EQ(error_field([&] { hand_track_from_json(short_hand); }), "samples[0].landmarks");
  Json bad_reason = j;
  bad_reason["samples"][3]["gap"] = "lost";
  EXPECT_EQ(error_field([&] { hand_track_from_json(bad_reason); }), "samples[3].gap");
}

TEST(JsonCodec, HandTrackCarriesTheHandsOpeningAndOrientationGaps) {
  HandTrack t;
  t.grasp_measure = GraspMeasure::closure;
  t.grasp_threshold_auto = true;
  t.grasp_threshold = 0.7, t.grasp_release_threshold = 0.73;
  t.orientation_feature = OrientationFeature::palm;
  for (int i = 0; i < 3; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    s.hand_opening = 0.9 - 0.1 * i;
    s.orientation_interpolated = i == 1;
    t.samples.push_back(s);
  }
  const Json j = to_json(t);
  EXPECT_EQ(j["grasp_measure"], "closure");
  EXPECT_EQ(j["samples"][1]["orientation_interpolated"], true);
  EXPECT_FALSE(j["samples"][0].contains("orientation_interpolated"));  // absent: false
  EXPECT_DOUBLE_EQ(j["samples"][2]["hand_opening"].get<double>(), 0.7);
  const HandTrack back = hand_track_from_json(j);
  EXPECT_EQ(to_json(back).dump(), j.dump());
  EXPECT_TRUE(back.samples[1].orientation_interpolated);
  EXPECT_DOUBLE_EQ(back.samples[2].grasp_signal(GraspMeasure::closure), 0.7);
  // A closure track's measure is its samples' opening: one without it is refused, by name.
  Json missing = j;
  missing["samples"][2].erase("hand_opening");
  EXPECT_EQ(error_field([&] { hand_track_from_json(missing); }), "samples[2].hand_opening");
}

TEST(JsonCodec, HandTrackVersion1StillReads) {
  const Json v1 = Json::parse(R"({"kind": "hand_track", "schema_version": 1, "orientation_feature": "palm",
    "grasp_threshold": 0.1, "filter_window": 1, "samples": [{"t": 0, "valid": false, "interpolated": false},
    {"t": 0.1, "valid": true, "interpolated": false, "wrist": [1, 2, 3], "hand": [1, 0, 0, 0],
     "gripper": [0.7071067811865476, 0, 0.7071067811865476, 0], "euler": {"yaw": 0, "pitch": 0, "roll": 0},
     "thumb_index": 0.05, "grasp": true}]})");
  const HandTrack t = hand_track_from_json(v1);
  EXPECT_EQ(t.grasp_measure, GraspMeasure::depth);  // version 1 tracks measured the grasp by depth
  EXPECT_FALSE(t.grasp_threshold_auto);
  EXPECT_DOUBLE_EQ(t.grasp_threshold, 0.1);
  EXPECT_FALSE(t.samples[1].landmarks);
  EXPECT_TRUE(t.samples[1].grasp);
}

// A sample's orientation is one fact: gripper and euler are derived from hand. Left out, they are
// derived (the angles unwrapped along the track); given, they must agree with the hand.
TEST(JsonCodec, HandTrackGripperAndEulerAreTheHandsOrRefused) {
  HandTrack t;
  t.orientation_feature = OrientationFeature::palm;
  for (int i = 0; i < 8; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = i != 6;  // a gap: the angles are unwrapped across it, not through its zeros
    if (s.valid) s.hand = quat_z(2.6 + 0.2 * i) * quat_y(0.3);  // the yaw passes pi: euler_from_quat wraps it
    s.euler = euler_from_quat(s.hand);
    t.samples.push_back(s);
  }
  unwrap_euler(t);
  const Json j = to_json(t);
  const Json& g = j["samples"][3]["gripper"];
  const Quat written(g[0].get<double>(), g[1].get<double>(), g[2].get<double>(), g[3].get<double>());  // w, x, y, z
  EXPECT_NEAR(angular_distance(written, gripper_from_hand(t.samples[3].hand)), 0, 1e-12);

  Json bare = j;
  for (std::size_t i = 0; i < 8; i += 2) bare["samples"][i].erase("gripper"), bare["samples"][i].erase("euler");  // some left out
  const HandTrack derived = hand_track_from_json(bare);
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    if (i == 6) continue;
    EXPECT_NEAR(derived.samples[i].euler.yaw, 2.6 + 0.2 * static_cast<double>(i), 1e-9) << "unwrapped past pi, sample " << i;
    EXPECT_NEAR(derived.samples[i].euler.pitch, 0.3, 1e-9);
    EXPECT_NEAR(angular_distance(derived.samples[i].gripper(), gripper_from_hand(t.samples[i].hand)), 0, 1e-12);
  }

  Json turned = j;
  turned["samples"][5]["euler"]["yaw"] = turned["samples"][5]["euler"]["yaw"].get<double>() + 2 * std::numbers::pi;
  const HandTrack unwrapped = hand_track_from_json(turned);  // a whole turn is the same orientation,
  EXPECT_NEAR(unwrapped.samples[5].euler.yaw, 3.6, 1e-9);    // and the track's angles stay continuous

  Json paper = j;  // a paper track's angles are its feature: they cannot be left out
  paper["orientation_feature"] = "paper";
  paper["samples"][3].erase("euler");
  EXPECT_EQ(error_field([&] { hand_track_from_json(paper); }), "samples[3].euler");

  Json off_gripper = j;
  off_gripper["samples"][2]["gripper"] = {1, 0, 0, 0};
  EXPECT_EQ(error_field([&] { hand_track_from_json(off_gripper); }), "samples[2].gripper");
  Json off_euler = j;
  off_euler["samples"][4]["euler"]["roll"] = 0.1;
  EXPECT_EQ(error_field([&] { hand_track_from_json(off_euler); }), "samples[4].euler");
}

TEST(JsonCodec, TrajectoryRoundTripAndCsv) {
  const Skill s = learn_skill(fixtures::smooth_demo(), {});
  const Trajectory traj = rollout(SkillModel(s), {});
  const Json j = to_json(traj);
  EXPECT_EQ(to_json(trajectory_from_json(Json::parse(j.dump()))).dump(), j.dump());
  const std::string csv = trajectory_to_csv(traj);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), traj.size() + 1);
  // Read back (what mimic execute --trajectory FILE.csv does): the same samples, to the digits written.
  const Trajectory back = trajectory_from_csv("# a comment\n" + csv + "\n");
  ASSERT_EQ(back.size(), traj.size());
  for (std::size_t i = 0; i < traj.size(); i += 37) {
    EXPECT_NEAR(back.samples[i].t, traj.samples[i].t, 1e-9);
    EXPECT_LT((back.samples[i].position - traj.samples[i].position).norm(), 1e-6);
    EXPECT_LT((back.samples[i].velocity - traj.samples[i].velocity).norm(), 1e-6);
    EXPECT_LT(back.samples[i].orientation.angularDistance(traj.samples[i].orientation), 1e-5);
    EXPECT_EQ(back.samples[i].gripper, traj.samples[i].gripper);
  }
  try {
    trajectory_from_csv("t,x,y,z\n0,1,2,3\n0,1,2,3\n");
    ADD_FAILURE() << "accepted a time that does not increase";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "csv.line 3.t");
  }
  EXPECT_THROW(trajectory_from_csv("t,x,y\n0,1,2\n"), InputError);
}

TEST(JsonCodec, DemonstrationRoundTripAndCsvReadsBack) {
  const Demonstration d = fixtures::smooth_demo();
  const Json j = to_json(d);
  EXPECT_EQ(to_json(demonstration_from_json(Json::parse(j.dump()))).dump(), j.dump());
  const Demonstration back = demonstration_from_csv(demonstration_to_csv(d));
  ASSERT_EQ(back.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(back.t[i], d.t[i]);
    EXPECT_EQ(back.position[i], d.position[i]);
    EXPECT_EQ(back.grip[i], d.grip[i]);
  }
  Json bad = j;
  bad["grip"][2] = 3;
  EXPECT_EQ(error_field([&] { demonstration_from_json(bad); }), "grip[2]");
}

TEST(JsonCodec, FastTrajectoryJsonEqualsTheCodec) {
  LearnParams p;
  p.orientation = OrientationMode::dmp;
  const Trajectory traj = rollout(SkillModel(learn_skill(fixtures::smooth_demo(), p)), {});
  std::string fast;
  write_trajectory_json(traj, fast);
  EXPECT_EQ(Json::parse(fast), to_json(traj));  // numbers round-trip exactly either way
  const Trajectory back = trajectory_from_json(Json::parse(fast));
  EXPECT_EQ(back.samples.back().position, traj.samples.back().position);
}

TEST(JsonCodec, FixedDecimalsRoundAndTrim) {
  auto fmt = [](double v, int d) {
    std::string s;
    append_number(s, v, NumberFormat::fixed(d));
    return s;
  };
  EXPECT_EQ(fmt(0.5099005905518310, 9), "0.509900591");
  EXPECT_EQ(fmt(-0.34, 9), "-0.34");
  EXPECT_EQ(fmt(2.0, 9), "2");
  EXPECT_EQ(fmt(-1e-12, 9), "0");
  EXPECT_EQ(fmt(123456.0000000004, 9), "123456");
  EXPECT_EQ(fmt(1e300, 9), "1e+300");  // too large for fixed: the full form
  EXPECT_EQ(fmt(0.9999999999, 9), "1");  // rounds up into the whole part
  EXPECT_EQ(fmt(-2.0000000004, 9), "-2");
  EXPECT_EQ(fmt(3.000000001, 9), "3.000000001");
  EXPECT_EQ(fmt(1.5, 0), "2");
  EXPECT_EQ(fmt(0.25, 12), "0.25");  // more than 9 decimals: the general path
  EXPECT_EQ(fmt(0.000000000001, 12), "0.000000000001");
  EXPECT_EQ(fmt(0.1, 9), "0.1");
  EXPECT_EQ(fmt(0.000001, 9), "0.000001");
  EXPECT_EQ(fmt(0.12345, 9), "0.12345");
  EXPECT_EQ(fmt(0.1, 0), "0");  // no decimals
  std::string full;
  append_number(full, 0.1 + 0.2, NumberFormat::full());
  EXPECT_EQ(full, "0.30000000000000004");
  // Fixed output reads back within half a unit of the last decimal.
  const Trajectory traj = rollout(SkillModel(learn_skill(fixtures::smooth_demo(), {})), {});
  std::string text;
  write_trajectory_json(traj, text, NumberFormat::fixed(9));
  const Trajectory back = trajectory_from_json(Json::parse(text));
  for (std::size_t i = 0; i < traj.size(); ++i)
    EXPECT_LT((back.samples[i].position - traj.samples[i].position).cwiseAbs().maxCoeff(), 0.51e-9);
}
