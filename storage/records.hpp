#pragma once
// The rows of the skill library, as the store hands them out. JSON-valued columns (reports,
// params, skills) travel as text: the store does not interpret them.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mimic::storage {

enum class Status { queued, running, done, failed };
const char* to_string(Status s);
Status parse_status(const std::string& s);

struct RecordingRow {
  std::string sha256;
  std::int64_t size = 0;
  std::string format;  // as uploaded: csv, json, archive or bag
  std::string created_at;
};

struct DemoRow {
  std::int64_t id = 0;
  std::string name;
  std::string recording_sha256;
  std::string format;
  Status status = Status::queued;
  std::int64_t frames_done = 0;
  std::int64_t frames_total = 0;
  std::optional<std::string> report;  // JSON
  std::optional<std::string> error;   // JSON {code, message, field}
  std::optional<std::string> content_kind;  // "demonstration" or "hand_track" once extracted
  std::optional<std::string> content;       // that document, JSON
  std::string created_at, updated_at;
};

enum class JobKind { extract, learn };
const char* to_string(JobKind k);

struct JobRow {
  std::int64_t id = 0;
  JobKind kind = JobKind::extract;
  std::int64_t demo_id = 0;
  Status state = Status::queued;
  std::optional<std::string> library, skill;  // learn target
  std::optional<std::string> params;          // JSON
  std::optional<std::int64_t> result_version;
  std::optional<std::int64_t> next_job;  // the learn job an extraction queued
  std::optional<std::string> error;  // JSON {code, message, field}
  std::int64_t attempts = 0;
  std::string created_at, updated_at;
  std::optional<std::string> lease_owner, lease_until;  // while running: who holds it, until when
  // A learn job from several demos (docs/promp.md): {"demos": [ids], "exclude_outliers": bool}
  // (JSON; demo_id is the first of them); none for one demo.
  std::optional<std::string> demo_set;
};

struct LibraryRow {
  std::string name;
  std::string description;
  std::string created_at;
};

// A page of a listing: at most `limit` rows after `after` (a name, or a version number), in order.
struct Page {
  std::int64_t limit = -1;  // -1: all
  std::string after;        // "" (or "0" for versions): from the first
};

struct SkillRow {
  std::string library, name, description, created_at;
  std::int64_t latest_version = 0;  // 0: none yet
  std::int64_t version_count = 0;
  std::map<std::string, std::int64_t> aliases;
  std::map<std::string, std::string> tags;
  std::optional<std::string> default_alias;  // unpinned requests follow it; none: the latest
};

struct VersionRow {
  std::string library, skill;
  std::int64_t number = 0;
  std::optional<std::int64_t> demo_id;  // null once imported elsewhere
  std::string params;                   // JSON, effective parameters
  std::string params_digest;
  std::string skill_json;  // the learned Skill document
  std::string digest;      // sha256 of skill_json
  std::string quality;     // JSON
  std::string lineage;     // JSON: where it came from (demo id, recording sha256, name)
  std::string created_at;
  std::string description;  // what people say of it (changeable; the content above is not)
  std::string tags = "{}";  // JSON object of strings, changeable
  bool archived = false;    // kept and served when asked for by number, never the latest nor aliased
};

struct NewVersion {
  std::optional<std::int64_t> demo_id;
  std::string params, params_digest, skill_json, digest, quality, lineage;
  // Learned from several demos (docs/promp.md): the distribution (JSON) stored beside it, and the
  // demos, each then kept from delete_demo.
  std::optional<std::string> distribution = std::nullopt;
  std::vector<std::int64_t> demo_ids = {};
};

// An API token (docs/api.md#tokens): its secret is never stored, only the secret's sha256.
struct TokenRow {
  std::string id;     // public: the part of the token before its secret
  std::string name;   // for people: who or what holds it
  std::string scope;  // read, write or admin
  std::string secret_sha256;
  std::string created_at;
  std::optional<std::string> revoked_at;
};

}  // namespace mimic::storage
