#pragma once
// A version learned from several demos (docs/promp.md) as a job, the way one demo's is: the route
// checks the request and queues it (server/routes/versions_from_demos.hpp), the runner reads the
// demos' contents from the store, a worker process (server/jobs/job_worker.hpp, under the same
// limits) aligns them and learns the distribution (learn/promp), and the store keeps the version
// with its distribution and its demos (SkillStore::finish_learning).
#include <cstdint>
#include <string>
#include <vector>

#include "server/jobs/job_work.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

// What a learn job from several demos names (storage::JobRow::demo_set, as JSON).
struct DemoSet {
  std::vector<std::int64_t> demos;
  bool exclude_outliers = false;
  std::string json() const;
  static DemoSet parse(const std::string& text);
};

// The params_digest of the version `set` learns with `params_json` (the learning parameters as the
// job stores them): its input is the demos in order, the parameters, and whether outliers are left out.
std::string demo_set_params_digest(const std::string& params_json, const DemoSet& set);

// Worker side, JobInput kind "learn_demos": content [{"kind": "hand_track"|"demonstration",
// "content": {...}}, ...] -> the payload {"skill": the mean skill, "quality": the version's quality,
// "distribution": the document stored beside it}. Throws InputError as learn_promp does.
JobOutcome learn_from_demos(const JobInput& in);

// Store side: the worker's input for `job` (its demos' contents, read now: NotFound for a demo
// deleted since, InputError naming demos for one without content), and the version its outcome is.
struct DemoSetJob {
  DemoSet set;
  JobInput input;
  Json lineage_demos = Json::array();  // {demo_id, demo_name, recording_sha256} per demo
  storage::DemoRow first;
};
DemoSetJob demo_set_job(const storage::JobRow& job, storage::SkillStore& store);
storage::NewVersion version_from_demos(const storage::JobRow& job, const DemoSetJob& in, const JobOutcome& out);

}  // namespace mimic::server
