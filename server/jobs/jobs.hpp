#pragma once
// What the job workers do, store side: a job's input read from the store, its work done by the
// JobExecutor (in a worker process, server/jobs/job_worker.hpp), its outcome recorded. extract: a
// stored recording -> the demo's content (a demonstration or a hand track) and its quality
// report. learn: a demo's content + params -> a skill version. Both record failures on the job
// (and the demo) as {code, message, field}.
#include <string>

#include "server/data/data_dir.hpp"
#include "server/jobs/job_worker.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

// Formats a recording can be uploaded in, by name (?format=) and what this build can read.
bool is_supported_format(const std::string& format);

// `by` holds the job's lease: what it writes is written only while it still does.
void run_extract(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, DataDir& data,
                 JobExecutor& executor);
void run_learn(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, JobExecutor& executor);

}  // namespace mimic::server
