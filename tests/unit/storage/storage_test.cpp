// The SkillStore contract, run against each backend: SQLite (a file in a temporary folder) and
// PostgreSQL (a new database per store on the server tests/support/postgres.sh started; its URL
// in the file MIMIC_TEST_POSTGRES_URL_FILE names). Backend-specific checks (migrations,
// integrity) follow the contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <tuple>
#include <unistd.h>

#include "storage/sql/migrations.hpp"
#include "storage/postgres/postgres_store.hpp"
#include "storage/sqlite/sqlite_store.hpp"

using namespace mimic::storage;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("mimic-storage-" + std::to_string(::getpid()) + "-" +
                                               std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string db() const { return (path / "mimic.db").string(); }
};

// The test server's URL (its maintenance database); the test fails when none was started.
std::string postgres_server_url() {
  const char* file = std::getenv("MIMIC_TEST_POSTGRES_URL_FILE");
  std::string url;
  if (file) std::getline(std::ifstream(file), url);
  if (url.empty()) throw std::runtime_error("no test PostgreSQL: run through ctest (tests/support/postgres.sh)");
  return url;
}

// A new, empty PostgreSQL database, dropped at the end.
class TempPgDatabase {
 public:
  TempPgDatabase() : server_(postgres_server_url()) {
    static std::atomic<int> counter{0};
    name_ = "mimic_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    PgConnection(server_).exec(("DROP DATABASE IF EXISTS " + name_ + "; ").c_str());
    PgConnection(server_).exec(("CREATE DATABASE " + name_).c_str());
  }
  ~TempPgDatabase() {
    try {
      PgConnection(server_).exec(("DROP DATABASE IF EXISTS " + name_ + " WITH (FORCE)").c_str());
    } catch (...) {
    }
  }
  std::string url() const { return server_.substr(0, server_.rfind('/') + 1) + name_; }

 private:
  std::string server_, name_;
};

// One store of the backend under test, with whatever holds its data.
struct TestStore {
  std::unique_ptr<TempDir> dir;
  std::unique_ptr<TempPgDatabase> database;
  std::unique_ptr<SkillStore> store;
  explicit TestStore(const std::string& backend) {
    if (backend == "sqlite") dir = std::make_unique<TempDir>();
    else database = std::make_unique<TempPgDatabase>();
    store = open();
  }
  // Another store on the same data: a second instance of the server.
  std::unique_ptr<SkillStore> open() const {
    if (dir) return std::make_unique<SqliteStore>(dir->db());
    return std::make_unique<PgStore>(database->url());
  }
  ~TestStore() { store.reset(); }  // before its database goes
};

class Storage : public testing::TestWithParam<std::string> {
 protected:
  // A store of this test's backend; each call a new, empty one.
  SkillStore& store() { return *stores_.emplace_back(std::make_unique<TestStore>(GetParam()))->store; }
  // A second store on the data of the last store(): what another mimicd on the same database sees.
  SkillStore& instance_beside() { return *others_.emplace_back(stores_.back()->open()); }

 private:
  std::vector<std::unique_ptr<TestStore>> stores_;
  std::vector<std::unique_ptr<SkillStore>> others_;  // destroyed before stores_ (declared after)
};

RecordingRow recording(const std::string& sha) { return {sha, 123, "csv", ""}; }

const Claimant kWorker{"worker-a", 30};

NewVersion new_version(std::int64_t demo, const std::string& digest) {
  return {demo, R"({"bases":30})", digest, R"({"kind":"skill"})", "sha-" + digest, R"({"reproduction_rmse":0.1})",
          R"({"demo_id":1})"};
}

// Runs the whole extract -> learn path for a new demo; returns the version.
VersionRow learn(SkillStore& s, const std::string& lib, const std::string& skill, const std::string& sha,
                 const std::string& params_digest) {
  auto created = s.create_demo(recording(sha), "demo", LearnTarget{lib, skill, "{}"});
  auto job = s.claim_job(kWorker);
  EXPECT_TRUE(job && job->kind == JobKind::extract);
  auto next = s.finish_extraction(kWorker, job->id, "demonstration", "{}", "{}");
  EXPECT_TRUE(next);
  auto learn_job = s.claim_job(kWorker);
  EXPECT_TRUE(learn_job && learn_job->kind == JobKind::learn);
  return s.finish_learning(kWorker, learn_job->id, new_version(created.demo.id, params_digest));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Backends, Storage, testing::Values("sqlite", "postgresql"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(SqliteStorage, MigratesAndRefusesANewerDatabase) {
  TempDir dir;
  { SqliteStore store(dir.db()); }
  {
    Database db(dir.db());
    auto st = db.prepare("PRAGMA user_version");
    st.step();
    EXPECT_EQ(st.integer(0), latest_schema_version());
    db.exec(("PRAGMA user_version = " + std::to_string(latest_schema_version() + 1)).c_str());
  }
  try {
    SqliteStore again(dir.db());
    FAIL() << "a newer database was opened";
  } catch (const SqliteError& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this build"), std::string::npos);
  }
}

// Both dialects write parameters $1..$n (storage/sql/sql.hpp); SQLite binds each by its number, so
// the order they appear in does not matter, and any other form is refused before it runs.
TEST(SqliteStorage, ParametersAreBoundByTheirNumber) {
  TempDir dir;
  Database db(dir.db());
  const SqlRows r = db.query("SELECT $2, $1, $2 || $1, $3 IS NULL, $4 * 2", {7, "x", std::nullopt, 0.25});
  ASSERT_EQ(r.size(), 1);
  EXPECT_EQ(r.text(0, 0), "x");
  EXPECT_EQ(r.integer(0, 1), 7);
  EXPECT_EQ(r.text(0, 2), "x7");
  EXPECT_EQ(r.integer(0, 3), 1);
  EXPECT_EQ(r.text(0, 4), "0.5");
  EXPECT_THROW(db.query("SELECT ?", {1}), SqliteError);         // not $n
  EXPECT_THROW(db.query("SELECT $1, $3", {1, 2}), SqliteError);  // a number missing
  EXPECT_THROW(db.query("SELECT $1, $2", {1}), SqliteError);     // a value missing
  EXPECT_THROW(r.integer(0, 0), StoreError);                     // "x" is no integer
}

TEST_P(Storage, DemoJobLifecycleAndRequeue) {
  SkillStore& s = store();
  auto created = s.create_demo(recording("aa"), "first", std::nullopt);
  EXPECT_EQ(created.demo.status, Status::queued);
  EXPECT_EQ(created.job.state, Status::queued);
  const Claimant crashing{"crashing", 0.3};
  auto job = s.claim_job(crashing);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->lease_owner, "crashing");
  EXPECT_EQ(s.demo(created.demo.id).status, Status::running);
  EXPECT_FALSE(s.claim_job(kWorker));  // nothing else queued, and its lease runs
  // A crash here: after restart (and, on a shared database, once no one renews the lease) the
  // running job is queued again and runs again.
  if (GetParam() == "postgresql") {
    EXPECT_EQ(s.requeue_interrupted(), 0);  // another instance may be running it
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(s.requeue_interrupted(), 1);
  auto again = s.claim_job(kWorker);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, job->id);
  EXPECT_EQ(again->attempts, 2);
  s.set_progress(created.demo.id, 5, 10);
  EXPECT_EQ(s.demo(created.demo.id).frames_done, 5);
  EXPECT_FALSE(s.finish_extraction(kWorker, again->id, "demonstration", R"({"kind":"demonstration"})", R"({"frames_total":10})"));
  const DemoRow d = s.demo(created.demo.id);
  EXPECT_EQ(d.status, Status::done);
  EXPECT_EQ(*d.content_kind, "demonstration");
  EXPECT_EQ(s.job(job->id).state, Status::done);
  EXPECT_EQ(s.job_counts()["done"], 1);
}

TEST_P(Storage, FailedJobMarksTheDemo) {
  SkillStore& s = store();
  auto created = s.create_demo(recording("bb"), "bad", std::nullopt);
  auto job = s.claim_job(kWorker);
  s.fail_job(kWorker, job->id, R"({"code":"bad_recording","message":"line 3"})");
  EXPECT_EQ(s.demo(created.demo.id).status, Status::failed);
  EXPECT_NE(s.demo(created.demo.id).error->find("line 3"), std::string::npos);
  EXPECT_EQ(s.job(job->id).state, Status::failed);
}

TEST_P(Storage, AnUploadSentAgainFindsItsDemoUnlessItFailed) {
  SkillStore& s = store();
  s.create_library("lab", "");
  const LearnTarget pick{"lab", "pick", R"({"bases":30})"};
  const auto plain = s.create_demo(recording("r1"), "demo", std::nullopt);
  const auto taught = s.create_demo(recording("r1"), "demo", pick);
  EXPECT_EQ(s.find_upload(recording("r1"), "demo", std::nullopt)->demo.id, plain.demo.id);
  EXPECT_EQ(s.find_upload(recording("r1"), "demo", std::nullopt)->job.id, plain.job.id);
  EXPECT_EQ(s.find_upload(recording("r1"), "demo", pick)->demo.id, taught.demo.id);
  EXPECT_FALSE(s.find_upload(recording("r1"), "other name", std::nullopt));
  EXPECT_FALSE(s.find_upload(recording("r2"), "demo", std::nullopt));
  EXPECT_FALSE(s.find_upload({"r1", 123, "json", ""}, "demo", std::nullopt));  // the bytes read as another format
  EXPECT_FALSE(s.find_upload(recording("r1"), "demo", LearnTarget{"lab", "pick", R"({"bases":31})"}));
  EXPECT_FALSE(s.find_upload(recording("r1"), "demo", LearnTarget{"lab", "place", R"({"bases":30})"}));
  // A failed demo is not reused: sending it again tries again.
  const auto job = s.claim_job(kWorker);
  ASSERT_EQ(job->id, plain.job.id);
  s.fail_job(kWorker, job->id, R"({"code":"bad","message":"x"})");
  EXPECT_FALSE(s.find_upload(recording("r1"), "demo", std::nullopt));
}

TEST_P(Storage, JobsAreListedByFilterAndPage) {
  SkillStore& s = store();
  s.create_library("lab", "");
  const auto a = s.create_demo(recording("a1"), "a", std::nullopt);
  const auto b = s.create_demo(recording("b1"), "b", LearnTarget{"lab", "pick", "{}"});
  const auto c = s.create_demo(recording("c1"), "c", std::nullopt);
  const auto first = s.claim_job(kWorker);  // a's extraction, then done
  ASSERT_EQ(first->id, a.job.id);
  s.finish_extraction(kWorker, first->id, "demonstration", R"({"kind":"demonstration"})", R"({"frames_total":1})");
  auto ids = [](const std::vector<JobRow>& rows) {
    std::vector<std::int64_t> out;
    for (const JobRow& j : rows) out.push_back(j.id);
    return out;
  };
  EXPECT_EQ(ids(s.jobs({}, 100, 0)), (std::vector<std::int64_t>{a.job.id, b.job.id, c.job.id}));
  EXPECT_EQ(ids(s.jobs({Status::queued, std::nullopt, std::nullopt}, 100, 0)), (std::vector<std::int64_t>{b.job.id, c.job.id}));
  EXPECT_EQ(ids(s.jobs({Status::done, JobKind::extract, std::nullopt}, 100, 0)), (std::vector<std::int64_t>{a.job.id}));
  EXPECT_TRUE(s.jobs({std::nullopt, JobKind::learn, std::nullopt}, 100, 0).empty());  // b's learn job comes later
  EXPECT_EQ(ids(s.jobs({std::nullopt, std::nullopt, c.demo.id}, 100, 0)), (std::vector<std::int64_t>{c.job.id}));
  // Pages: two, then the rest after the last id seen.
  EXPECT_EQ(ids(s.jobs({}, 2, 0)), (std::vector<std::int64_t>{a.job.id, b.job.id}));
  EXPECT_EQ(ids(s.jobs({}, 2, b.job.id)), (std::vector<std::int64_t>{c.job.id}));
}

TEST_P(Storage, OnlyAQueuedJobIsCancelled) {
  SkillStore& s = store();
  const auto a = s.create_demo(recording("a1"), "a", std::nullopt);
  const auto b = s.create_demo(recording("b1"), "b", std::nullopt);
  ASSERT_EQ(s.claim_job(kWorker)->id, a.job.id);
  EXPECT_THROW(s.cancel_job(a.job.id, R"({"code":"cancelled"})"), Conflict);  // running
  const JobRow cancelled = s.cancel_job(b.job.id, R"({"code":"cancelled"})");
  EXPECT_EQ(cancelled.state, Status::failed);
  EXPECT_EQ(s.demo(b.demo.id).status, Status::failed);
  EXPECT_THROW(s.cancel_job(b.job.id, "{}"), Conflict);  // ended
  EXPECT_THROW(s.cancel_job(999, "{}"), NotFound);
  EXPECT_FALSE(s.claim_job(kWorker));  // the cancelled job is never claimed
}

TEST_P(Storage, VersionsAreNumberedPerSkillAndIdenticalInputReturnsTheExistingOne) {
  SkillStore& s = store();
  s.create_library("paper", "the paper's task");
  const VersionRow v1 = learn(s, "paper", "sponge-to-box", "s1", "p1");
  const VersionRow v2 = learn(s, "paper", "sponge-to-box", "s2", "p1");
  const VersionRow other = learn(s, "paper", "wipe", "s3", "p1");
  EXPECT_EQ(v1.number, 1);
  EXPECT_EQ(v2.number, 2);
  EXPECT_EQ(other.number, 1);
  // The same demo and params again: the existing version, no new number.
  auto learn_again = s.enqueue_learn(*v1.demo_id, {"paper", "sponge-to-box", "{}"});
  ASSERT_EQ(s.claim_job(kWorker)->id, learn_again.id);
  EXPECT_EQ(s.finish_learning(kWorker, learn_again.id, new_version(*v1.demo_id, "p1")).number, 1);
  EXPECT_EQ(s.job(learn_again.id).result_version, 1);
  EXPECT_EQ(s.versions("paper", "sponge-to-box", {}).size(), 2u);
  EXPECT_TRUE(s.find_version("paper", "sponge-to-box", *v1.demo_id, "p1"));
  const SkillRow skill = s.skill("paper", "sponge-to-box");
  EXPECT_EQ(skill.latest_version, 2);
  EXPECT_EQ(skill.version_count, 2);
}

// A version learned from several demos (docs/promp.md): numbered with the others, its distribution
// and its demos (in input order) stored beside it and gone with it; the same demos and params again
// return it.
TEST_P(Storage, AVersionFromSeveralDemosKeepsItsDistribution) {
  SkillStore& s = store();
  s.create_library("paper", "");
  const VersionRow one = learn(s, "paper", "sponge-to-box", "s1", "p1");
  const VersionRow two = learn(s, "paper", "other", "s2", "p1");
  const NewVersion v = new_version(*one.demo_id, "p1+demos");
  const std::vector<std::int64_t> ids = {*two.demo_id, *one.demo_id};  // in input order, not by id
  const VersionRow made = s.add_distribution_version("paper", "sponge-to-box", v, ids, R"({"samples":[]})");
  EXPECT_EQ(made.number, 2);
  EXPECT_EQ(s.version_demos("paper", "sponge-to-box", 2), ids);
  EXPECT_EQ(s.version_demos("paper", "sponge-to-box", 1), std::vector{*one.demo_id});  // from one demo
  EXPECT_THROW(s.version_demos("paper", "sponge-to-box", 3), NotFound);
  using Demos = std::map<std::int64_t, std::vector<std::int64_t>>;
  EXPECT_EQ(s.version_demos("paper", "sponge-to-box", 1, 9), (Demos{{1, {*one.demo_id}}, {2, ids}}));  // a listing's page
  EXPECT_EQ(s.version_distribution("paper", "sponge-to-box", 2), R"({"samples":[]})");
  EXPECT_FALSE(s.version_distribution("paper", "sponge-to-box", 1));
  EXPECT_EQ(s.add_distribution_version("paper", "sponge-to-box", v, ids, "{}").number, 2);
  EXPECT_EQ(s.versions("paper", "sponge-to-box", {}).size(), 2u);
  EXPECT_EQ(s.latest_version("paper", "sponge-to-box"), 2);
  EXPECT_THROW(s.add_distribution_version("nowhere", "x", v, ids, "{}"), NotFound);
  // Every demo of it stays while it does: the second is no other version's of this skill.
  s.delete_skill("paper", "other");
  try {
    s.delete_demo(*two.demo_id);
    ADD_FAILURE() << "a demo of a version was deleted";
  } catch (const Conflict& e) {
    EXPECT_NE(std::string(e.what()).find("paper/sponge-to-box v2"), std::string::npos) << e.what();
  }
  s.delete_skill("paper", "sponge-to-box");
  EXPECT_FALSE(s.version_distribution("paper", "sponge-to-box", 2));
  s.delete_demo(*two.demo_id);
}

// A learn job from several demos (docs/promp.md): queued naming them, finished with the distribution
// and the demos stored as add_distribution_version stores them; an export carries the distribution
// and an import restores it (without the demos, which stay behind).
TEST_P(Storage, ALearnJobFromSeveralDemosKeepsTheDistributionAndAnExportCarriesIt) {
  SkillStore& s = store();
  SkillStore& t = store();
  s.create_library("paper", "");
  const VersionRow one = learn(s, "paper", "a", "m1", "p1");
  const VersionRow two = learn(s, "paper", "b", "m2", "p1");
  const std::string set = R"({"demos":[)" + std::to_string(*one.demo_id) + "," + std::to_string(*two.demo_id) +
                          R"(],"exclude_outliers":false})";
  const JobRow queued = s.enqueue_learn(*one.demo_id, {"paper", "many", "{}", set});
  EXPECT_EQ(queued.demo_set, set);
  const auto job = s.claim_job(kWorker);
  ASSERT_TRUE(job);
  EXPECT_EQ(std::pair(job->id, job->demo_set), std::pair(queued.id, std::optional(set)));
  NewVersion v = new_version(*one.demo_id, "p1+demos");
  v.distribution = R"({"samples":[[1]]})";
  v.demo_ids = {*one.demo_id, *two.demo_id};
  EXPECT_EQ(s.finish_learning(kWorker, job->id, v).number, 1);
  EXPECT_EQ(s.job(job->id).result_version, 1);
  EXPECT_EQ(s.version_distribution("paper", "many", 1), v.distribution);
  EXPECT_FALSE(s.version_distribution("paper", "a", 1));
  s.delete_skill("paper", "b");
  EXPECT_THROW(s.delete_demo(*two.demo_id), Conflict);  // one of the version's demos
  EXPECT_FALSE(s.enqueue_learn(*one.demo_id, {"paper", "a", "{}"}).demo_set);  // one demo: no set
  const auto doc = s.export_library("paper");
  ASSERT_EQ(doc.skills.size(), 2u);
  EXPECT_EQ(doc.skills[0].distributions.size(), 0u);  // "a", from one demo
  EXPECT_EQ(doc.skills[1].distributions.at(1), v.distribution);
  t.import_library(doc);
  EXPECT_EQ(t.version_distribution("paper", "many", 1), v.distribution);
  EXPECT_EQ(t.version_demos("paper", "many", 1), std::vector<std::int64_t>{});  // its demos are the origin's
  EXPECT_EQ(s.version_demos("paper", "many", 1), v.demo_ids);
  EXPECT_FALSE(t.version_distribution("paper", "a", 1));
  EXPECT_EQ(t.export_library("paper").skills[1].distributions, doc.skills[1].distributions);
}

// A demo deleted while a learn job from several demos ran (nothing names it yet, so the delete is
// allowed): the job's version is refused, not stored naming a demo that is gone.
TEST_P(Storage, ADemoDeletedWhileItsSeveralDemoJobRanIsNotNamedByAVersion) {
  SkillStore& s = store();
  s.create_library("paper", "");
  const VersionRow one = learn(s, "paper", "a", "m1", "p1");
  const VersionRow two = learn(s, "paper", "b", "m2", "p1");
  s.delete_skill("paper", "b");
  const std::string set = R"({"demos":[)" + std::to_string(*one.demo_id) + "," + std::to_string(*two.demo_id) +
                          R"(],"exclude_outliers":false})";
  s.enqueue_learn(*one.demo_id, {"paper", "many", "{}", set});
  const auto job = s.claim_job(kWorker);
  ASSERT_TRUE(job);
  s.delete_demo(*two.demo_id);
  NewVersion v = new_version(*one.demo_id, "p1+demos");
  v.distribution = R"({"samples":[[1]]})";
  v.demo_ids = {*one.demo_id, *two.demo_id};
  EXPECT_THROW(s.finish_learning(kWorker, job->id, v), NotFound);
  EXPECT_FALSE(s.version_distribution("paper", "many", 1));
  EXPECT_FALSE(s.job(job->id).result_version);
}

TEST_P(Storage, AliasesTagsAndNotFound) {
  SkillStore& s = store();
  s.create_library("lib", "");
  learn(s, "lib", "skill", "x1", "p");
  learn(s, "lib", "skill", "x2", "p");
  s.set_alias("lib", "skill", "stable", 1);
  EXPECT_EQ(s.resolve_alias("lib", "skill", "stable"), 1);
  s.set_alias("lib", "skill", "stable", 2);
  EXPECT_EQ(s.resolve_alias("lib", "skill", "stable"), 2);
  EXPECT_THROW(s.set_alias("lib", "skill", "stable", 9), NotFound);
  EXPECT_THROW(s.resolve_alias("lib", "skill", "nope"), NotFound);
  EXPECT_THROW(s.resolve_alias("lib", "nope", "stable"), NotFound);
  s.update_skill("lib", "skill", {"picks things", std::map<std::string, std::string>{{"robot", "panda"}}, std::nullopt});
  const SkillRow row = s.skill("lib", "skill");
  EXPECT_EQ(row.description, "picks things");
  EXPECT_EQ(row.tags.at("robot"), "panda");
  EXPECT_EQ(row.aliases.at("stable"), 2);
  s.delete_alias("lib", "skill", "stable");
  EXPECT_THROW(s.delete_alias("lib", "skill", "stable"), NotFound);
  EXPECT_THROW(s.version("lib", "skill", 3), NotFound);
  EXPECT_THROW(s.library("other"), NotFound);
  EXPECT_THROW(s.create_library("lib", ""), Conflict);
}

TEST_P(Storage, UnpinnedRequestsFollowTheDefaultAlias) {
  SkillStore& s = store();
  s.create_library("lib", "");
  learn(s, "lib", "skill", "d1", "p");
  learn(s, "lib", "skill", "d2", "p");
  EXPECT_EQ(s.resolve_version("lib", "skill", std::nullopt, std::nullopt).number, 2);  // the latest
  s.set_alias("lib", "skill", "stable", 1);
  EXPECT_THROW(s.update_skill("lib", "skill", {std::nullopt, std::nullopt, std::optional<std::string>("nope")}), NotFound);
  s.update_skill("lib", "skill", {std::nullopt, std::nullopt, std::optional<std::string>("stable")});
  EXPECT_EQ(s.skill("lib", "skill").default_alias, "stable");
  learn(s, "lib", "skill", "d3", "p");  // a new version changes nothing unpinned requests get
  EXPECT_EQ(s.resolve_version("lib", "skill", std::nullopt, std::nullopt).number, 1);
  EXPECT_EQ(s.resolve_version("lib", "skill", 3, std::nullopt).number, 3);  // pinned ones still choose
  s.set_alias("lib", "skill", "stable", 3);
  EXPECT_EQ(s.resolve_version("lib", "skill", std::nullopt, std::nullopt).number, 3);
  EXPECT_THROW(s.delete_alias("lib", "skill", "stable"), Conflict);  // the default stays resolvable
  const auto doc = s.export_library("lib");
  s.delete_library("lib");
  s.import_library(doc);
  EXPECT_EQ(s.skill("lib", "skill").default_alias, "stable");
  s.update_skill("lib", "skill", {std::nullopt, std::nullopt, std::optional<std::string>()});  // none again
  EXPECT_EQ(s.skill("lib", "skill").default_alias, std::nullopt);
  EXPECT_NO_THROW(s.delete_alias("lib", "skill", "stable"));
  EXPECT_EQ(s.resolve_version("lib", "skill", std::nullopt, std::nullopt).number, 3);
}

TEST_P(Storage, AVersionsDescriptionAndTagsChangeItsContentDoesNot) {
  SkillStore& s = store();
  s.create_library("lib", "");
  const VersionRow before = learn(s, "lib", "skill", "v1", "p");
  EXPECT_EQ(std::pair(before.description, before.tags), (std::pair<std::string, std::string>{"", "{}"}));
  s.update_version("lib", "skill", 1, std::string("validated"), std::string(R"({"cell":"3"})"));
  s.update_version("lib", "skill", 1, std::nullopt, std::nullopt);  // nothing given: nothing changes
  const VersionRow after = s.version("lib", "skill", 1);
  EXPECT_EQ(std::pair(after.description, after.tags), (std::pair<std::string, std::string>{"validated", R"({"cell":"3"})"}));
  EXPECT_EQ(std::tuple(after.digest, after.skill_json, after.params), std::tuple(before.digest, before.skill_json, before.params));
  const auto doc = s.export_library("lib");
  s.delete_library("lib");
  s.import_library(doc);
  EXPECT_EQ(s.version("lib", "skill", 1).description, "validated");
  EXPECT_THROW(s.update_version("lib", "skill", 2, std::string("x"), std::nullopt), NotFound);
}

TEST_P(Storage, DemoDeletionIsRefusedWhileAVersionDependsOnIt) {
  SkillStore& s = store();
  s.create_library("lib", "");
  const VersionRow v = learn(s, "lib", "skill", "y1", "p");
  EXPECT_THROW(s.delete_demo(*v.demo_id), Conflict);
  EXPECT_NO_THROW(s.demo(*v.demo_id));
  s.delete_library("lib");
  EXPECT_NO_THROW(s.delete_demo(*v.demo_id));
  EXPECT_THROW(s.demo(*v.demo_id), NotFound);
  EXPECT_THROW(s.delete_demo(*v.demo_id), NotFound);
}

TEST_P(Storage, ExportImportRoundTripAndNamesAreData) {
  SkillStore& s = store();
  SkillStore& t = store();
  const std::string lib = "robert'); DROP TABLE versions; --";
  s.create_library(lib, "quotes are data");
  learn(s, lib, "skill \"1\"", "z1", "p");
  learn(s, lib, "skill \"1\"", "z2", "p");
  s.set_alias(lib, "skill \"1\"", "stable", 1);
  s.update_skill(lib, "skill \"1\"", {std::nullopt, std::map<std::string, std::string>{{"k", "v"}}, std::nullopt});
  const auto doc = s.export_library(lib);
  t.import_library(doc);
  const auto back = t.export_library(lib);
  ASSERT_EQ(back.skills.size(), 1u);
  EXPECT_EQ(back.skills[0].versions.size(), 2u);
  EXPECT_EQ(back.skills[0].versions[1].skill_json, doc.skills[0].versions[1].skill_json);
  EXPECT_FALSE(back.skills[0].versions[0].demo_id);  // lineage kept as text, not as a foreign key
  EXPECT_EQ(back.skills[0].versions[0].lineage, doc.skills[0].versions[0].lineage);
  EXPECT_EQ(back.skills[0].skill.aliases.at("stable"), 1);
  EXPECT_EQ(back.skills[0].skill.tags.at("k"), "v");
  EXPECT_THROW(t.import_library(doc), Conflict);
  EXPECT_GT(t.database_bytes(), 0);
  if (auto* sqlite = dynamic_cast<SqliteStore*>(&t)) {
    EXPECT_EQ(sqlite->integrity_check(), "ok");
  }
}

// Instances on one database: each queued job is claimed once, concurrent versions of one skill
// get distinct numbers 1..N, and racing moves of an alias leave it on one of the versions.
TEST_P(Storage, InstancesSharingADatabaseClaimOnceAndNumberDistinctly) {
  SkillStore& a = store();
  SkillStore& b = instance_beside();
  a.create_library("lab", "");
  constexpr int kJobs = 12;
  std::vector<std::int64_t> demo_of_job(1000, 0);
  // Every extraction queued before any learn job, so the claims below take them in turn.
  for (int i = 0; i < kJobs; ++i) a.create_demo(recording("race" + std::to_string(i)), "demo", LearnTarget{"lab", "pick", "{}"});
  for (int i = 0; i < kJobs; ++i) {
    const auto extract = a.claim_job(kWorker);
    ASSERT_TRUE(extract && extract->kind == JobKind::extract);
    const auto learn_job = a.finish_extraction(kWorker, extract->id, "demonstration", "{}", "{}");
    ASSERT_TRUE(learn_job);
    demo_of_job.at(static_cast<std::size_t>(learn_job->id)) = extract->demo_id;
  }
  std::mutex m;
  std::vector<std::int64_t> claimed, numbers;
  auto worker = [&](SkillStore& s, const Claimant& by) {
    while (auto job = s.claim_job(by)) {
      const std::string params_digest = std::to_string(job->id);  // a version of its own per job
      const VersionRow v = s.finish_learning(by, job->id, new_version(demo_of_job.at(static_cast<std::size_t>(job->id)), params_digest));
      std::lock_guard lock(m);
      claimed.push_back(job->id);
      numbers.push_back(v.number);
    }
  };
  {
    std::vector<std::jthread> threads;
    for (int i = 0; i < 4; ++i) threads.emplace_back(worker, std::ref(i % 2 ? a : b), Claimant{"worker-" + std::to_string(i), 30});
  }
  ASSERT_EQ(claimed.size(), static_cast<std::size_t>(kJobs));
  EXPECT_EQ(std::set(claimed.begin(), claimed.end()).size(), claimed.size()) << "a job was claimed twice";
  std::sort(numbers.begin(), numbers.end());
  for (int i = 0; i < kJobs; ++i) EXPECT_EQ(numbers[static_cast<std::size_t>(i)], i + 1);
  {
    std::vector<std::jthread> movers;
    for (int i = 0; i < 4; ++i)
      movers.emplace_back([&, i] {
        for (int k = 0; k < 10; ++k) (i % 2 ? a : b).set_alias("lab", "pick", "stable", 1 + (i * 10 + k) % kJobs);
      });
  }
  const std::int64_t stable = b.resolve_alias("lab", "pick", "stable");
  EXPECT_TRUE(stable >= 1 && stable <= kJobs);
  EXPECT_EQ(a.skill("lab", "pick").aliases.size(), 1u);
}

// An archived version stays (served by number, exported) but is never the latest nor aliased;
// a deleted skill takes its versions, aliases and tags with it, unless a job is learning it.
TEST_P(Storage, ArchivedVersionsAndDeletedSkills) {
  SkillStore& s = store();
  s.create_library("lab", "");
  learn(s, "lab", "pick", "a1", "p1");
  learn(s, "lab", "pick", "a2", "p2");
  const auto latest = [&] { return s.resolve_version("lab", "pick", std::nullopt, std::nullopt).number; };
  EXPECT_EQ(latest(), 2);
  s.set_archived("lab", "pick", 2, true);
  EXPECT_TRUE(s.version("lab", "pick", 2).archived);
  EXPECT_EQ(latest(), 1);                                                        // the latest not archived
  EXPECT_EQ(s.resolve_version("lab", "pick", 2, std::nullopt).number, 2);        // by number: served
  EXPECT_THROW(s.set_alias("lab", "pick", "stable", 2), Conflict);               // no alias on it
  s.set_alias("lab", "pick", "stable", 1);
  EXPECT_THROW(s.set_archived("lab", "pick", 1, true), Conflict);                // aliased: refused
  EXPECT_FALSE(s.version("lab", "pick", 1).archived);
  EXPECT_TRUE(s.export_library("lab").skills[0].versions[1].archived);
  s.delete_alias("lab", "pick", "stable");
  s.set_archived("lab", "pick", 1, true);
  EXPECT_THROW(latest(), NotFound);                                               // every version archived
  s.set_archived("lab", "pick", 2, false);
  EXPECT_EQ(latest(), 2);
  EXPECT_THROW(s.set_archived("lab", "pick", 9, true), NotFound);
  // A new version is numbered after the archived ones.
  EXPECT_EQ(learn(s, "lab", "pick", "a3", "p3").number, 3);

  // Deleting a skill: refused while a job would learn it, then everything of it goes.
  s.create_demo(recording("a4"), "demo", LearnTarget{"lab", "pick", "{}"});
  EXPECT_THROW(s.delete_skill("lab", "pick"), Conflict);
  const auto job = s.claim_job(kWorker);
  ASSERT_TRUE(job);
  s.fail_job(kWorker, job->id, R"({"code":"test","message":"stopped"})");
  s.set_alias("lab", "pick", "stable", 3);
  s.delete_skill("lab", "pick");
  EXPECT_THROW(s.skill("lab", "pick"), NotFound);
  EXPECT_THROW(s.version("lab", "pick", 1), NotFound);
  EXPECT_THROW(s.resolve_version("lab", "pick", std::nullopt, "stable"), NotFound);
  EXPECT_THROW(s.delete_skill("lab", "pick"), NotFound);
  EXPECT_EQ(learn(s, "lab", "pick", "a5", "p5").number, 1);  // learned again: numbered anew
}

TEST_P(Storage, TokensAreIssuedListedAndRevokedOnce) {
  SkillStore& s = store();
  const TokenRow t = s.create_token("0123456789ab", "robot-3", "read", std::string(64, 'f'));
  EXPECT_EQ(std::tie(t.id, t.name, t.scope, t.secret_sha256),
            std::make_tuple(std::string("0123456789ab"), std::string("robot-3"), std::string("read"), std::string(64, 'f')));
  EXPECT_FALSE(t.revoked_at);
  EXPECT_THROW(s.create_token("0123456789ab", "again", "write", std::string(64, 'e')), Conflict);
  EXPECT_THROW(s.create_token("0123456789ac", "bad scope", "root", std::string(64, 'e')), StoreError);
  s.create_token("ba9876543210", "operator", "admin", std::string(64, 'e'));
  ASSERT_EQ(s.tokens().size(), 2u);
  EXPECT_EQ(s.token("0123456789ab")->name, "robot-3");
  EXPECT_FALSE(s.token("ffffffffffff"));
  const TokenRow revoked = s.revoke_token("0123456789ab");
  ASSERT_TRUE(revoked.revoked_at);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(s.revoke_token("0123456789ab").revoked_at, revoked.revoked_at);  // the first time kept
  EXPECT_TRUE(s.token("0123456789ab")->revoked_at);
  EXPECT_FALSE(s.token("ba9876543210")->revoked_at);
  EXPECT_THROW(s.revoke_token("ffffffffffff"), NotFound);
}

// What a request resolves to (the latest version, an alias, the default alias) changes for every
// instance when one of them changes it: at once on the instance that made the change, and within
// seconds on the others (PostgreSQL's instances keep answers until notified, docs/postgresql.md).
std::int64_t resolved_soon(SkillStore& s, std::optional<std::string> alias, std::int64_t want) {
  std::int64_t got = 0;
  for (int i = 0; i < 500; ++i) {  // 5 s at most
    got = s.resolve_version("lab", "pick", std::nullopt, alias).number;
    if (got == want) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return got;
}

TEST_P(Storage, WhatARequestResolvesToChangesForEveryInstance) {
  SkillStore& a = store();
  SkillStore& b = instance_beside();
  a.create_library("lab", "");
  learn(a, "lab", "pick", "r1", "p1");
  EXPECT_EQ(b.resolve_version("lab", "pick", std::nullopt, std::nullopt).number, 1);
  learn(a, "lab", "pick", "r2", "p2");  // a new latest version
  EXPECT_EQ(a.resolve_version("lab", "pick", std::nullopt, std::nullopt).number, 2);
  EXPECT_EQ(resolved_soon(b, std::nullopt, 2), 2);
  a.set_alias("lab", "pick", "stable", 1);
  EXPECT_EQ(b.resolve_version("lab", "pick", std::nullopt, "stable").number, 1);
  a.set_alias("lab", "pick", "stable", 2);  // moved
  EXPECT_EQ(a.resolve_version("lab", "pick", std::nullopt, "stable").number, 2);
  EXPECT_EQ(resolved_soon(b, "stable", 2), 2);
  a.set_alias("lab", "pick", "old", 1);
  b.update_skill("lab", "pick", {std::nullopt, std::nullopt, std::optional<std::string>("old")});  // default alias
  EXPECT_EQ(b.resolve_version("lab", "pick", std::nullopt, std::nullopt).number, 1);
  EXPECT_EQ(resolved_soon(a, std::nullopt, 1), 1);
  b.delete_alias("lab", "pick", "stable");
  EXPECT_THROW(b.resolve_version("lab", "pick", std::nullopt, "stable"), NotFound);
  for (int i = 0; i < 500; ++i) {
    try {
      a.resolve_version("lab", "pick", std::nullopt, "stable");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    } catch (const NotFound&) {
      break;
    }
  }
  EXPECT_THROW(a.resolve_version("lab", "pick", std::nullopt, "stable"), NotFound);
}

// A job whose instance stops renewing its lease is claimed by another, as another attempt; from
// then on only the new holder can finish it, so it is done once.
TEST_P(Storage, AJobWhoseLeaseRanOutIsClaimedAgainAndFinishedOnce) {
  SkillStore& s = store();
  SkillStore& other = instance_beside();
  const auto created = s.create_demo(recording("lease"), "demo", std::nullopt);
  const Claimant stalled{"stalled", 0.4}, healthy{"healthy", 30};
  const auto first = s.claim_job(stalled);
  ASSERT_TRUE(first);
  EXPECT_EQ(s.renew_leases(stalled), 1);
  EXPECT_FALSE(other.claim_job(healthy));  // held
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto again = other.claim_job(healthy);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, first->id);
  EXPECT_EQ(again->attempts, 2);
  EXPECT_EQ(again->lease_owner, "healthy");
  EXPECT_EQ(s.renew_leases(stalled), 0);
  EXPECT_THROW(s.finish_extraction(stalled, first->id, "demonstration", "{}", "{}"), Conflict);
  EXPECT_EQ(s.demo(created.demo.id).status, Status::running);  // nothing written
  EXPECT_FALSE(other.finish_extraction(healthy, again->id, "demonstration", R"({"kind":"demonstration"})", "{}"));
  EXPECT_EQ(s.job(first->id).state, Status::done);
  EXPECT_THROW(s.fail_job(stalled, first->id, R"({"code":"late"})"), Conflict);
  EXPECT_EQ(s.job(first->id).state, Status::done);
  EXPECT_EQ(s.demo(created.demo.id).status, Status::done);
  EXPECT_THROW(s.finish_extraction(healthy, 999, "demonstration", "{}", "{}"), NotFound);
}

// Renewed in time, a lease keeps the job with its holder however long the job takes.
TEST_P(Storage, ARenewedLeaseKeepsTheJob) {
  SkillStore& s = store();
  s.create_demo(recording("renewed"), "demo", std::nullopt);
  const Claimant busy{"busy", 0.5}, other{"other", 30};
  ASSERT_TRUE(s.claim_job(busy));
  for (int i = 0; i < 6; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_EQ(s.renew_leases(busy), 1);
    EXPECT_FALSE(s.claim_job(other)) << i;
  }
}

TEST(PostgresStorage, MigratesOnceAndRefusesANewerDatabase) {
  TempPgDatabase db;
  { PgStore first(db.url()), second(db.url()); }  // the second finds it migrated
  PgConnection c(db.url());
  EXPECT_EQ(c.query("SELECT version FROM schema_version").integer(0, 0), latest_postgres_schema_version());
  c.query("UPDATE schema_version SET version = $1", {latest_postgres_schema_version() + 1});
  try {
    PgStore again(db.url());
    FAIL() << "a newer database was opened";
  } catch (const PgError& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this build"), std::string::npos);
  }
}

TEST(PostgresStorage, ErrorsHaveBackendNeutralKinds) {
  // No server at this port: unavailable, whatever libpq says.
  try {
    PgStore none("postgresql://mimic@127.0.0.1:1/postgres?connect_timeout=2");
    FAIL() << "connected to nothing";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::unavailable);
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos);
  }
  EXPECT_EQ(PgError("40001", "serialization").kind(), StoreError::Kind::busy);
  EXPECT_EQ(PgError("53100", "disk full").kind(), StoreError::Kind::full);
  EXPECT_EQ(PgError("57P01", "admin shutdown").kind(), StoreError::Kind::unavailable);
  EXPECT_EQ(PgError("25006", "read-only transaction").kind(), StoreError::Kind::unavailable);
  EXPECT_EQ(PgError("42601", "syntax").kind(), StoreError::Kind::other);
  EXPECT_EQ(SqliteError(SQLITE_BUSY, "busy").kind(), StoreError::Kind::busy);
  EXPECT_EQ(SqliteError(SQLITE_FULL, "full").kind(), StoreError::Kind::full);
}

// A pooled connection whose server session ended (a database restart, an administrator) fails its
// next statement without running it: a read or a BEGIN runs again on a new session, and a write
// outside a transaction is refused as unavailable (it may have committed before its reply was lost).
TEST(PostgresStorage, ADroppedConnectionRunsItsNextReadAgainButNotAWrite) {
  TempPgDatabase db;
  PgConnection c(db.url()), admin(db.url());
  c.exec("CREATE TABLE t (x integer)");
  const auto terminate = [&] {
    const auto pid = c.query("SELECT pg_backend_pid()").integer(0, 0);
    admin.query("SELECT pg_terminate_backend($1::integer)", {pid});
  };
  terminate();
  EXPECT_EQ(c.query("SELECT 1 + 1").integer(0, 0), 2);
  terminate();
  {
    SqlTransaction tx(c);
    c.query("INSERT INTO t VALUES (1)");
    tx.commit();
  }
  terminate();
  try {
    c.query("INSERT INTO t VALUES (2)");
    FAIL() << "a write ran again on a new session";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::unavailable) << e.what();
  }
  c.reset_if_broken();
  EXPECT_EQ(c.query("SELECT count(*) FROM t").integer(0, 0), 1);
}

// The connection that hears changes is cut (an administrator, a restart): answers kept before are
// not served after a change made meanwhile, and once it is back, changes are heard again.
TEST(PostgresStorage, ResolutionsStayCurrentWhenTheListeningConnectionIsCut) {
  TempPgDatabase db;
  PgStore a(db.url()), b(db.url());
  a.create_library("lab", "");
  learn(a, "lab", "pick", "r1", "p1");
  learn(a, "lab", "pick", "r2", "p2");
  b.set_alias("lab", "pick", "stable", 1);
  EXPECT_EQ(resolved_soon(a, "stable", 1), 1);
  PgConnection admin(db.url());
  const auto cut = [&] {
    return admin.query("SELECT count(pg_terminate_backend(pid)) FROM pg_stat_activity WHERE datname = current_database()"
                       " AND query = 'LISTEN mimic_resolution'").integer(0, 0);
  };
  EXPECT_EQ(cut(), 2);  // a's and b's
  const auto until = [](auto done) {
    for (int i = 0; i < 500 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return done();
  };
  ASSERT_TRUE(until([&] { return !a.hears_changes(); })) << "the cut was not noticed";
  // Not listening: nothing kept, so a change made meanwhile is what a resolves at once.
  b.set_alias("lab", "pick", "stable", 2);
  EXPECT_EQ(a.resolve_version("lab", "pick", std::nullopt, "stable").number, 2);
  ASSERT_TRUE(until([&] { return a.hears_changes(); })) << "not listening again";
  EXPECT_EQ(a.resolve_version("lab", "pick", std::nullopt, "stable").number, 2);
  b.set_alias("lab", "pick", "stable", 1);
  EXPECT_EQ(resolved_soon(a, "stable", 1), 1);
}

// A job whose worker is killed every time it runs (as a recording that takes its reader's memory
// would have it, were the worker not capped) is not run forever: killed max_attempts times, it is
// failed, its demo too, and never claimed again.
TEST_P(Storage, AJobWhoseWorkerIsKilledMaxAttemptsTimesIsFailed) {
  SkillStore& s = store();
  const auto created = s.create_demo(recording("crashes"), "hostile", std::nullopt);
  const auto other = s.create_demo(recording("fine"), "fine", std::nullopt);
  const Claimant capped{"capped", 30, 3};
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const auto job = s.claim_job(capped);
    ASSERT_TRUE(job) << attempt;
    EXPECT_EQ(job->id, created.job.id);
    EXPECT_EQ(job->attempts, attempt);
    const bool again = s.retry_job(capped, job->id);  // its worker was killed
    EXPECT_EQ(again, attempt < 3);
    EXPECT_EQ(s.job(job->id).state, again ? Status::queued : Status::failed);
    EXPECT_EQ(s.demo(created.demo.id).status, again ? Status::queued : Status::failed);
  }
  const auto next = s.claim_job(capped);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, other.job.id);  // the hostile one is never claimed again
  const JobRow given_up = s.job(created.job.id);
  const std::string error = given_up.error.value_or("");
  EXPECT_NE(error.find(R"("code":"unusable_recording")"), std::string::npos) << error;
  EXPECT_NE(error.find("worker was killed 3 times"), std::string::npos) << error;
  EXPECT_EQ(s.demo(created.demo.id).error.value_or(""), error);
  EXPECT_THROW(s.retry_job(kWorker, next->id), Conflict);  // only its holder may put it back
  EXPECT_FALSE(s.claim_job(capped));
}

// The server dying while a job runs is not counted against the job: it ran in a worker of its own
// (server/jobs/job_worker.hpp), so the death was not its doing; however often, it runs again.
TEST_P(Storage, AJobInterruptedByRestartsRunsAgainWhateverTheCount) {
  if (GetParam() == "postgresql") GTEST_SKIP() << "PostgreSQL requeues on lease expiry (tested above with a lease)";
  SkillStore& s = store();
  const auto created = s.create_demo(recording("restarts"), "demo", std::nullopt);
  const Claimant server{"server", 30, 3};
  for (int start = 1; start <= 5; ++start) {
    const auto job = s.claim_job(server);
    ASSERT_TRUE(job) << start;
    EXPECT_EQ(job->attempts, start);
    EXPECT_EQ(s.requeue_interrupted(), 1);  // killed with the server; the next start requeues it
  }
  const auto job = s.claim_job(server);
  ASSERT_TRUE(job);
  EXPECT_FALSE(s.finish_extraction(server, job->id, "demonstration", "{}", "{}"));
  EXPECT_EQ(s.demo(created.demo.id).status, Status::done);
}
