#include "server/routes/views.hpp"

namespace mimic::server {
namespace {
Json parsed_or_null(const std::optional<std::string>& s) { return s ? Json::parse(*s) : Json(nullptr); }
std::string job_url(std::int64_t id) { return "/v1/jobs/" + std::to_string(id); }
}  // namespace

Json demo_view(const storage::DemoRow& d) {
  return {{"id", d.id},
          {"name", d.name},
          {"status", storage::to_string(d.status)},
          {"format", d.format},
          {"recording", {{"sha256", d.recording_sha256}}},
          {"progress", {{"frames_done", d.frames_done}, {"frames_total", d.frames_total}}},
          {"report", parsed_or_null(d.report)},
          {"error", parsed_or_null(d.error)},
          {"content_kind", d.content_kind ? Json(*d.content_kind) : Json(nullptr)},
          {"created_at", d.created_at},
          {"updated_at", d.updated_at},
          {"links", {{"self", "/v1/demos/" + std::to_string(d.id)}, {"track", "/v1/demos/" + std::to_string(d.id) + "/track"}}}};
}

Json job_view(const storage::JobRow& j) {
  Json target = nullptr;
  if (j.library && j.skill) target = {{"library", *j.library}, {"skill", *j.skill}};
  Json view = {{"id", j.id},
               {"kind", storage::to_string(j.kind)},
               {"state", storage::to_string(j.state)},
               {"demo", j.demo_id},
               {"learn", target},
               {"params", parsed_or_null(j.params)},
               {"result_version", j.result_version ? Json(*j.result_version) : Json(nullptr)},
               {"next_job", j.next_job ? Json(*j.next_job) : Json(nullptr)},
               {"error", parsed_or_null(j.error)},
               {"attempts", j.attempts},
               // Which instance holds a running job, and until when (docs/postgresql.md).
               {"lease", j.lease_owner && j.state == storage::Status::running ? Json{{"owner", *j.lease_owner}, {"until", j.lease_until ? Json(*j.lease_until) : Json(nullptr)}}
                                       : Json(nullptr)},
               {"created_at", j.created_at},
               {"updated_at", j.updated_at},
               {"links", {{"self", job_url(j.id)}, {"demo", "/v1/demos/" + std::to_string(j.demo_id)}}}};
  // A learn job from several demos (docs/promp.md) names them (`demo` is the first).
  if (j.demo_set)
    if (const Json set = Json::parse(*j.demo_set, nullptr, false); set.is_object()) {
      view["demos"] = set.value("demos", Json::array());
      view["exclude_outliers"] = set.value("exclude_outliers", false);
    }
  return view;
}

Json library_view(const storage::LibraryRow& l) {
  return {{"name", l.name}, {"description", l.description}, {"created_at", l.created_at}};
}

Json skill_view(const storage::SkillRow& s) {
  return {{"library", s.library},
          {"name", s.name},
          {"description", s.description},
          {"created_at", s.created_at},
          {"latest_version", s.latest_version ? Json(s.latest_version) : Json(nullptr)},
          {"version_count", s.version_count},
          {"aliases", s.aliases},
          {"tags", s.tags},
          {"default_alias", s.default_alias ? Json(*s.default_alias) : Json(nullptr)}};
}

Json version_view(const storage::VersionRow& v, bool include_skill, const std::vector<std::int64_t>& demos) {
  Json j = {{"library", v.library},
            {"skill", v.skill},
            {"number", v.number},
            {"demo", v.demo_id ? Json(*v.demo_id) : Json(nullptr)},
            {"demos", demos},
            {"params", Json::parse(v.params)},
            {"quality", Json::parse(v.quality)},
            {"lineage", Json::parse(v.lineage)},
            {"digest", v.digest},
            {"created_at", v.created_at},
            {"description", v.description},
            {"tags", Json::parse(v.tags)},
            {"archived", v.archived}};
  if (include_skill) j["skill_document"] = Json::parse(v.skill_json);
  return j;
}

Json version_view(storage::SkillStore& store, const storage::VersionRow& v, bool include_skill) {
  return version_view(v, include_skill, store.version_demos(v.library, v.skill, v.number));
}

}  // namespace mimic::server
