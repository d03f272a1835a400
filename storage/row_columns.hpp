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
// The error of a job whose worker was killed Claimant::max_attempts times: an SQL expression
// over the job's row as retry_job updates it, the same text in both backends.
inline constexpr const char* kGivenUpError =
    "'{\"code\":\"' || CASE kind WHEN 'extract' THEN 'unusable_recording' ELSE 'learning_failed' END || "
    "'\",\"message\":\"the job''s worker was killed ' || (worker_kills + 1) || ' times before it finished (out of "
    "memory, or from outside); it is not run again\",\"field\":null}'";
inline constexpr const char* kTokenColumns = "id, name, scope, secret_sha256, created_at, revoked_at";

}  // namespace mimic::storage::rows
