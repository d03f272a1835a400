#pragma once
// What the job workers do. extract: a stored recording -> the demo's content (a demonstration or
// a hand track) and its quality report. learn: a demo's content + params -> a skill version.
// Both record failures on the job (and the demo) as {code, message, field}.
#include <memory>
#include <mutex>

#include "learn/hands/hand_models.hpp"
#include "server/data_dir.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

// Formats a recording can be uploaded in, by name (?format=) and what this build can read.
bool is_supported_format(const std::string& format);

// The MediaPipe Hands models, loaded by the first job that needs them and then shared. A failed
// load (missing models) fails that job with the error naming the file and is tried again next time.
class HandModelsProvider {
 public:
  explicit HandModelsProvider(std::string dir) : dir_(std::move(dir)) {}
  std::shared_ptr<const hands::HandModels> get();

 private:
  std::string dir_;
  std::mutex mutex_;
  std::shared_ptr<const hands::HandModels> models_;
};

// `by` holds the job's lease: what it writes is written only while it still does.
void run_extract(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, DataDir& data,
                 HandModelsProvider& models);
void run_learn(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store);

}  // namespace mimic::server
