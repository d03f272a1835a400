#pragma once
// The columns every backend selects for a demo, a job, a version and a token, in the order its row
// reader takes them: one list, so the backends read the same rows.
namespace mimic::storage::rows {

inline constexpr const char* kDemoColumns =
    "id, name, recording_sha256, format, status, frames_done, frames_total, report, error, "
    "content_kind, content, created_at, updated_at";
inline constexpr const char* kJobColumns =
    "id, kind, demo_id, state, library, skill, params, result_version, error, attempts, created_at, "
    "updated_at, next_job, lease_owner, lease_until";
inline constexpr const char* kVersionColumns =
    "library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage, "
    "created_at, description, tags, archived";
inline constexpr const char* kTokenColumns = "id, name, scope, secret_sha256, created_at, revoked_at";

}  // namespace mimic::storage::rows
