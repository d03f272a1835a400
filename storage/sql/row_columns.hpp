#pragma once
// The columns the store selects for each kind of row, with the fields they fill in that order:
// read_row() reads any of them from a result, so there is one row reader, not one per row kind
// and backend. A static_assert holds each column list and its fields to the same length.
#include <string_view>
#include <tuple>

#include "storage/records.hpp"
#include "storage/sql/sql.hpp"

namespace mimic::storage::rows {

// A row kind: the columns selected (SQL), the fields they fill, in that order.
template <class Row, class... Field>
struct Table {
  const char* columns;
  std::tuple<Field Row::*...> fields;
};
// Spelled out: clang before 17 deduces no aggregate's arguments (P1816), GCC does.
template <class Row, class... Field>
Table(const char*, std::tuple<Field Row::*...>) -> Table<Row, Field...>;

constexpr std::size_t count_columns(std::string_view list) {
  std::size_t n = 1;
  for (char c : list) n += c == ',';
  return n;
}

inline constexpr Table kDemo{
    "id, name, recording_sha256, format, status, frames_done, frames_total, report, error, content_kind, content, "
    "created_at, updated_at",
    std::tuple(&DemoRow::id, &DemoRow::name, &DemoRow::recording_sha256, &DemoRow::format, &DemoRow::status,
               &DemoRow::frames_done, &DemoRow::frames_total, &DemoRow::report, &DemoRow::error, &DemoRow::content_kind,
               &DemoRow::content, &DemoRow::created_at, &DemoRow::updated_at)};

inline constexpr Table kJob{"id, kind, demo_id, state, library, skill, params, result_version, error, attempts, "
                            "created_at, updated_at, next_job, lease_owner, lease_until, demo_set",
                            std::tuple(&JobRow::id, &JobRow::kind, &JobRow::demo_id, &JobRow::state, &JobRow::library,
                                       &JobRow::skill, &JobRow::params, &JobRow::result_version, &JobRow::error,
                                       &JobRow::attempts, &JobRow::created_at, &JobRow::updated_at, &JobRow::next_job,
                                       &JobRow::lease_owner, &JobRow::lease_until, &JobRow::demo_set)};

inline constexpr Table kVersion{
    "library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage, created_at, "
    "description, tags, archived",
    std::tuple(&VersionRow::library, &VersionRow::skill, &VersionRow::number, &VersionRow::demo_id, &VersionRow::params,
               &VersionRow::params_digest, &VersionRow::skill_json, &VersionRow::digest, &VersionRow::quality,
               &VersionRow::lineage, &VersionRow::created_at, &VersionRow::description, &VersionRow::tags,
               &VersionRow::archived)};

inline constexpr Table kLibrary{"name, description, created_at",
                                std::tuple(&LibraryRow::name, &LibraryRow::description, &LibraryRow::created_at)};

inline constexpr Table kToken{"id, name, scope, secret_sha256, created_at, revoked_at",
                              std::tuple(&TokenRow::id, &TokenRow::name, &TokenRow::scope, &TokenRow::secret_sha256,
                                         &TokenRow::created_at, &TokenRow::revoked_at)};

template <class Row, class... Field>
constexpr bool columns_match_fields(const Table<Row, Field...>& t) {
  return count_columns(t.columns) == sizeof...(Field);
}
static_assert(columns_match_fields(kDemo) && columns_match_fields(kJob) && columns_match_fields(kVersion) &&
              columns_match_fields(kLibrary) && columns_match_fields(kToken));

// One value into a field of its type.
inline void read_value(const SqlRows& r, int row, int col, std::int64_t& out) { out = r.integer(row, col); }
inline void read_value(const SqlRows& r, int row, int col, std::string& out) { out = r.text(row, col); }
inline void read_value(const SqlRows& r, int row, int col, std::optional<std::string>& out) { out = r.optional_text(row, col); }
inline void read_value(const SqlRows& r, int row, int col, std::optional<std::int64_t>& out) { out = r.optional_integer(row, col); }
inline void read_value(const SqlRows& r, int row, int col, bool& out) { out = r.integer(row, col) != 0; }
inline void read_value(const SqlRows& r, int row, int col, Status& out) { out = parse_status(r.text(row, col)); }
inline void read_value(const SqlRows& r, int row, int col, JobKind& out) {
  out = r.text(row, col) == "extract" ? JobKind::extract : JobKind::learn;
}

// Row `row` of a result whose columns are the table's (from its first column).
template <class Row, class... Field>
Row read_row(const SqlRows& r, int row, const Table<Row, Field...>& table) {
  Row out;
  int col = 0;
  std::apply([&](auto... field) { (read_value(r, row, col++, out.*field), ...); }, table.fields);
  return out;
}

// Every row of such a result.
template <class Row, class... Field>
std::vector<Row> read_rows(const SqlRows& r, const Table<Row, Field...>& table) {
  std::vector<Row> out;
  out.reserve(static_cast<std::size_t>(r.size()));
  for (int i = 0; i < r.size(); ++i) out.push_back(read_row(r, i, table));
  return out;
}

// The error of a job whose worker was killed Claimant::max_attempts times: an SQL expression over
// the job's row as retry_job updates it.
inline constexpr const char* kGivenUpError =
    "'{\"code\":\"' || CASE kind WHEN 'extract' THEN 'unusable_recording' ELSE 'learning_failed' END || "
    "'\",\"message\":\"the job''s worker was killed ' || (worker_kills + 1) || ' times before it finished (out of "
    "memory, or from outside); it is not run again\",\"field\":null}'";

}  // namespace mimic::storage::rows
