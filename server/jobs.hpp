#pragma once
// What the job workers do. extract: a stored recording -> the demo's content (a demonstration or
// a hand track) and its quality report. learn: a demo's content + params -> a skill version.
// Both record failures on the job (and the demo) as {code, message, field}.
#include "server/data_dir.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

// Formats a recording can be uploaded in, by name (?format=) and what this build can read.
bool is_supported_format(const std::string& format);

void run_extract(const storage::JobRow& job, storage::SkillStore& store, DataDir& data);
void run_learn(const storage::JobRow& job, storage::SkillStore& store);

}  // namespace mimic::server
