// The job workers below the socket: run_extract and run_learn on a SQLite store and a data folder
// in a temporary directory, claimed the way JobRunner's workers claim them (no HTTP, no threads,
// the work done in this process).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/json/json_codec.hpp"
#include "server/data/data_dir.hpp"
#include "server/jobs/jobs.hpp"
#include "server/jobs/learn_from_demos.hpp"
#include "storage/sqlite/sqlite_store.hpp"

using namespace mimic;
using namespace mimic::server;
namespace fs = std::filesystem;

namespace {

// 2 s at 30 Hz: a minimum-jerk reach of 0.3 m in x with a `bump` (5 cm) in z.
std::string reach_csv(double bump = 0.05) {
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i <= 60; ++i) {
    const double u = i / 60.0, s = u * u * u * (10 - 15 * u + 6 * u * u);
    csv += std::to_string(2 * u) + "," + std::to_string(0.3 + 0.3 * s) + ",0," + std::to_string(0.2 + bump * std::sin(std::numbers::pi * u)) + "\n";
  }
  return csv;
}

// A short paper-feature hand track; `gripper_of` writes each sample's gripper from that hand.
std::string hand_track_json(const Quat& gripper_of) {
  HandTrack t;
  t.orientation_feature = OrientationFeature::paper;
  for (int i = 0; i < 30; ++i) {
    HandSample s;
    s.t = i / 30.0;
    s.valid = true;
    s.wrist = Vec3(0.3 + 0.01 * i, 0, 0.2);
    s.hand = quat_z(0.01 * i);
    s.euler = euler_from_quat(s.hand);
    s.thumb_index = i < 15 ? 0.09 : 0.02;
    t.samples.push_back(s);
  }
  Json j = to_json(t);
  j["samples"][0]["gripper"] = {gripper_of.w(), gripper_of.x(), gripper_of.y(), gripper_of.z()};
  return j.dump();
}

class Jobs : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mimic-jobs-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    data_ = std::make_unique<DataDir>(root_.string());
    store_ = std::make_unique<storage::SqliteStore>(data_->database_path());
    store_->create_library("lib", "");
  }
  void TearDown() override {
    store_.reset();
    data_.reset();
    fs::remove_all(root_);
  }

  // Stores `bytes` as a recording of `format` and queues its demo, as an upload does.
  storage::SkillStore::CreatedDemo upload(const std::string& bytes, const std::string& format, const std::string& params = "{}") {
    const std::string path = data_->new_upload_path();
    std::ofstream(path, std::ios::binary) << bytes;
    const DataDir::Stored stored = data_->store_upload(path, format);
    return store_->create_demo({stored.sha256, stored.size, format, ""}, "demo", storage::LearnTarget{"lib", "skill", params});
  }
  // Claims the next job and runs it as a worker would.
  storage::JobRow run_next() {
    const auto job = store_->claim_job(worker_);
    EXPECT_TRUE(job);
    if (job->kind == storage::JobKind::extract)
      run_extract(worker_, *job, *store_, *data_, executor_);
    else
      run_learn(worker_, *job, *store_, executor_);
    return store_->job(job->id);
  }
  static Json error_of(const storage::JobRow& job) { return Json::parse(job.error.value_or("{}")); }

  const storage::Claimant worker_{"test-worker", 30};
  fs::path root_;
  std::unique_ptr<DataDir> data_;
  std::unique_ptr<storage::SqliteStore> store_;
  // In this process (the worker process is tested through mimicd); CSV and JSON run no network.
  JobExecutor executor_{[] {
    JobSettings s;
    s.models_dir = "no-models-needed";
    return s;
  }()};
};

}  // namespace

TEST_F(Jobs, ACsvUploadIsExtractedThenLearnedIntoAVersionWithItsLineage) {
  const auto created = upload(reach_csv(), "csv");
  const storage::JobRow extract = run_next();
  EXPECT_EQ(extract.state, storage::Status::done);
  const storage::DemoRow demo = store_->demo(created.demo.id);
  EXPECT_EQ(demo.status, storage::Status::done);
  EXPECT_EQ(demo.content_kind, "demonstration");
  EXPECT_EQ(Json::parse(*demo.report)["source"], "trajectory_csv");
  EXPECT_EQ(demo.frames_done, 61);
  ASSERT_TRUE(extract.next_job);

  const storage::JobRow learn = run_next();
  EXPECT_EQ(learn.id, *extract.next_job);
  EXPECT_EQ(learn.state, storage::Status::done) << learn.error.value_or("");
  ASSERT_EQ(learn.result_version, 1);
  const storage::VersionRow v = store_->version("lib", "skill", 1);
  const Skill skill = skill_from_json(Json::parse(v.skill_json));
  EXPECT_LT(skill.quality.reproduction_rmse, 0.5e-3);  // a clean CSV, learned as given
  EXPECT_EQ(Json::parse(v.lineage)["recording_sha256"], demo.recording_sha256);
  EXPECT_FALSE(store_->claim_job(worker_));  // nothing left
}

TEST_F(Jobs, AnUnreadableRecordingFailsItsJobNamingTheFieldAndQueuesNoLearning) {
  const auto created = upload("t,x,y,z\n0,1,2\n", "csv");
  const storage::JobRow extract = run_next();
  EXPECT_EQ(extract.state, storage::Status::failed);
  const Json error = error_of(extract);
  EXPECT_EQ(error["code"], "unusable_recording");
  EXPECT_NE(error["field"].get<std::string>().find("line 2"), std::string::npos) << error.dump();
  EXPECT_EQ(store_->demo(created.demo.id).status, storage::Status::failed);
  EXPECT_FALSE(store_->claim_job(worker_));
}

TEST_F(Jobs, AHandTrackWhoseGripperIsNotItsHandsIsRefusedAtExtraction) {
  upload(hand_track_json(Quat::Identity()), "json");
  const storage::JobRow extract = run_next();
  EXPECT_EQ(extract.state, storage::Status::failed);
  EXPECT_EQ(error_of(extract)["field"], "samples[0].gripper") << extract.error.value_or("");
}

TEST_F(Jobs, ALearnJobThatCannotLearnFailsNamingTheParameterAndStoresNoVersion) {
  // The track was extracted with the paper feature; learning with another is refused.
  upload(hand_track_json(gripper_from_hand(quat_z(0))), "json", R"({"orientation_feature": "palm"})");
  EXPECT_EQ(run_next().state, storage::Status::done);
  const storage::JobRow learn = run_next();
  EXPECT_EQ(learn.state, storage::Status::failed);
  EXPECT_EQ(error_of(learn)["code"], "unlearnable");
  EXPECT_EQ(error_of(learn)["field"], "orientation_feature");
  EXPECT_THROW(store_->version("lib", "skill", 1), storage::NotFound);
}

// A learn job from several demos (docs/promp.md) runs as one demo's does: its version stored with
// the distribution and every demo in its lineage; what learning refuses fails the job naming the
// field, and stores nothing.
TEST_F(Jobs, ALearnJobFromSeveralDemosStoresItsDistributionOrFailsNamingTheField) {
  std::vector<std::int64_t> ids;
  for (const double bump : {0.04, 0.05, 0.065}) {
    ids.push_back(upload(reach_csv(bump), "csv").demo.id);
    EXPECT_EQ(run_next().state, storage::Status::done);  // extraction
    EXPECT_EQ(run_next().state, storage::Status::done);  // its own version of lib/skill
  }
  const DemoSet set{ids, false};
  store_->enqueue_learn(ids.front(), {"lib", "many", "{}", set.json()});
  const storage::JobRow learn = run_next();
  ASSERT_EQ(learn.state, storage::Status::done) << learn.error.value_or("");
  EXPECT_EQ(learn.result_version, 1);
  const storage::VersionRow v = store_->version("lib", "many", 1);
  EXPECT_EQ(v.params_digest, demo_set_params_digest("{}", set));
  EXPECT_EQ(Json::parse(v.quality)["distribution"]["demos"], 3);
  const Json lineage = Json::parse(v.lineage);
  ASSERT_EQ(lineage["demos"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(lineage["demos"][i]["demo_id"], ids[i]);
  const auto distribution = store_->version_distribution("lib", "many", 1);
  ASSERT_TRUE(distribution);
  EXPECT_EQ(Json::parse(*distribution)["samples"].size(), 3u);
  EXPECT_THROW(store_->delete_demo(ids[2]), storage::Conflict);  // one of its demos

  store_->enqueue_learn(ids.front(), {"lib", "other", R"({"formulation":"original"})", set.json()});
  const storage::JobRow refused = run_next();
  EXPECT_EQ(refused.state, storage::Status::failed);
  EXPECT_EQ(error_of(refused)["code"], "unlearnable");
  EXPECT_EQ(error_of(refused)["field"], "formulation");
  EXPECT_THROW(store_->version("lib", "other", 1), storage::NotFound);
}
