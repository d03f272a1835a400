// A job's work below the store (server/jobs/job_work.hpp): the budgets a demonstration is held to before
// it is parsed or stored (samples, the size of a JSON recording, coordinates, duration), errors that
// name the row and the field, and none that names the machine.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "learn/dmp/rollout.hpp"
#include "server/jobs/job_work.hpp"

using namespace mimic::server;
namespace fs = std::filesystem;

namespace {

class JobWork : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mimic-job-work-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  JobOutcome extract(const std::string& bytes, const std::string& format, const DemoLimits& limits = {}) {
    const fs::path file = dir_ / ("recording." + format);
    std::ofstream(file, std::ios::binary) << bytes;
    JobInput in;
    in.kind = "extract";
    in.format = format;
    in.recording = file.string();
    in.scratch = (dir_ / "scratch").string();
    in.models_dir = "no-models-needed";
    return do_job(in, models_, {}, limits);
  }

  fs::path dir_;
  HandModelsProvider models_{"no-models-needed"};
};

std::string rows(int n, const char* x = "0.4") {
  std::string csv = "# a comment\nt,x,y,z\n";
  for (int i = 0; i < n; ++i) csv += std::to_string(i * 0.01) + "," + (i == 3 ? x : "0.4") + ",0.1," + std::to_string(0.2 + 0.001 * i) + "\n";
  return csv;
}

}  // namespace

TEST_F(JobWork, ACsvDemonstrationBecomesItsDocument) {
  const JobOutcome out = extract(rows(50), "csv");
  ASSERT_TRUE(out.ok) << out.error.dump();
  EXPECT_EQ(out.kind, "demonstration");
  const auto doc = nlohmann::json::parse(out.payload);
  EXPECT_EQ(doc["kind"], "demonstration");
  EXPECT_EQ(doc["t"].size(), 50u);
  EXPECT_DOUBLE_EQ(doc["position"][49][2].get<double>(), 0.2 + 0.001 * 49);  // every double as written
  EXPECT_EQ(out.report["frames_total"], 50);
}

TEST_F(JobWork, ACoordinatePastTenMetresIsRefusedNamingItsLineAndColumn) {
  // Finding 9 of issue 35: 1e308 learned, and every trajectory of that version was then a 422.
  const JobOutcome out = extract(rows(50, "1e308"), "csv");
  ASSERT_FALSE(out.ok);
  EXPECT_EQ(out.error["code"], "unusable_recording");
  EXPECT_EQ(out.error["field"], "line 6, column x");  // a comment, the header, then rows 0 to 3
  EXPECT_NE(out.error["message"].get<std::string>().find("within 10 m"), std::string::npos) << out.error.dump();
  const std::string json = R"({"kind":"demonstration","schema_version":1,"t":[0,0.1,0.2,0.3,0.4,0.5],)"
                           R"("position":[[0,0,0],[0,0,0],[0,-20,0],[0,0,0],[0,0,0],[0,0,0]],)"
                           R"("orientation":[[1,0,0,0],[1,0,0,0],[1,0,0,0],[1,0,0,0],[1,0,0,0],[1,0,0,0]],"grip":[0,0,0,0,0,0]})";
  const JobOutcome from_json = extract(json, "json");
  ASSERT_FALSE(from_json.ok);
  EXPECT_EQ(from_json.error["field"], "position[2][1]");
}

TEST_F(JobWork, ADemonstrationLongerThanAnHourIsRefused) {
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i < 10; ++i) csv += std::to_string(i * 500) + ",0.4,0.1,0.2\n";
  const JobOutcome out = extract(csv, "csv");
  ASSERT_FALSE(out.ok);
  EXPECT_EQ(out.error["field"], "line 11, column t");
}

TEST_F(JobWork, ACsvOfMoreRowsThanADemonstrationMayHaveIsRefusedBeforeItIsParsed) {
  DemoLimits limits;
  limits.max_samples = 40;
  const JobOutcome out = extract(rows(41), "csv", limits);
  ASSERT_FALSE(out.ok);
  EXPECT_EQ(out.error["field"], "demo");
  EXPECT_NE(out.error["message"].get<std::string>().find("has 41 samples; a demonstration may have at most 40"), std::string::npos)
      << out.error.dump();
  EXPECT_TRUE(extract(rows(40), "csv", limits).ok);
}

TEST_F(JobWork, AJsonRecordingPastItsSizeOrNestingIsRefusedBeforeItIsParsed) {
  DemoLimits limits;
  limits.max_json_bytes = 1 << 20;
  const JobOutcome big = extract(std::string(2 << 20, ' ') + "{}", "json", limits);
  ASSERT_FALSE(big.ok);
  EXPECT_EQ(big.error["field"], "body");
  EXPECT_NE(big.error["message"].get<std::string>().find("at most 1 MiB"), std::string::npos) << big.error.dump();
  const JobOutcome deep = extract(std::string(100000, '[') + std::string(100000, ']'), "json");
  ASSERT_FALSE(deep.ok);
  EXPECT_NE(deep.error["message"].get<std::string>().find("deeper than 64 levels"), std::string::npos) << deep.error.dump();
}

TEST_F(JobWork, ErrorsNameTheProblemNotTheMachine) {
  // An archive that is not one: the reader names the file it was given; the error must not.
  const JobOutcome out = extract("PK\x03\x04 not really a zip", "archive");
  ASSERT_FALSE(out.ok);
  const std::string message = out.error["message"];
  EXPECT_EQ(message.find(dir_.string()), std::string::npos) << message;
  EXPECT_EQ(message.find("recording.archive"), std::string::npos) << message;
}

TEST(DemoLimitsOf, TheSampleCapIsWhatLearningCanReproduce) {
  // A longer demo would extract, then fail at learning with a rollout limit's message.
  EXPECT_EQ(DemoLimits{}.max_samples, mimic::RolloutRequest{}.max_samples);
}
