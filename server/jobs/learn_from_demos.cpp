#include "server/jobs/learn_from_demos.hpp"

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "learn/features/prepared_demonstration.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"
#include "server/data/data_dir.hpp"
#include "server/jobs/version_documents.hpp"

namespace mimic::server {

std::string DemoSet::json() const { return dump_json(Json{{"demos", demos}, {"exclude_outliers", exclude_outliers}}); }

DemoSet DemoSet::parse(const std::string& text) {
  const Json j = parse_json_text(text, "demo_set");
  DemoSet s;
  try {
    s.demos = j.at("demos").get<std::vector<std::int64_t>>();
    s.exclude_outliers = j.at("exclude_outliers").get<bool>();
  } catch (const Json::exception&) {
    throw InputError("demos", "the job's demo set is not {demos, exclude_outliers}");
  }
  if (s.demos.empty()) throw InputError("demos", "the job names no demo");
  return s;
}

std::string demo_set_params_digest(const std::string& params_json, const DemoSet& set) {
  return sha256_hex(params_json + "|demos=" + Json(set.demos).dump() + "|exclude_outliers=" +
                    (set.exclude_outliers ? "true" : "false"));
}

JobOutcome learn_from_demos(const JobInput& in) {
  const LearnParams params = learn_params_from_json(parse_json_text(in.params, "params"));
  Json list = parse_json_text(in.content, "content");
  std::vector<Demonstration> demos;
  LearnParams used = params;
  for (const Json& d : list) {
    const Json& content = d.at("content");
    PreparedDemonstration p = prepare_content(d.at("kind").get<std::string>(), content, params);
    if (demos.empty()) used = p.used;
    demos.push_back(std::move(p.demo));
  }
  list = nullptr;  // the documents go before the work
  PrompOptions options;
  options.exclude_outliers = in.exclude_outliers;
  const Promp promp = learn_promp(demos, used, options);
  Json quality = version_quality(promp.mean);
  quality["distribution"] = to_json(promp.quality);
  // In the payload, not the report: the distribution holds a profile per sample of the common clock,
  // past what the worker's answer line may carry.
  JobOutcome out;
  out.ok = true;
  out.kind = "skill_distribution";
  out.payload = dump_json(Json{{"skill", to_json(promp.mean)}, {"quality", quality}, {"distribution", distribution_json(promp)}});
  return out;
}

DemoSetJob demo_set_job(const storage::JobRow& job, storage::SkillStore& store) {
  DemoSetJob out;
  out.set = DemoSet::parse(job.demo_set.value_or(""));
  out.input.kind = "learn_demos";
  out.input.params = job.params.value_or("{}");
  out.input.exclude_outliers = out.set.exclude_outliers;
  std::string& content = out.input.content;
  content = "[";
  for (const std::int64_t id : out.set.demos) {
    const storage::DemoRow d = store.demo(id);
    if (d.status != storage::Status::done || !d.content || !d.content_kind)
      throw InputError("demos", "demo " + std::to_string(id) + " has no extracted content");
    if (content.size() > 1) content += ',';
    content += R"({"kind":)" + Json(*d.content_kind).dump() + R"(,"content":)" + *d.content + "}";
    out.lineage_demos.push_back(demo_lineage(d));
    if (id == out.set.demos.front()) out.first = d;
  }
  content += "]";
  return out;
}

storage::NewVersion version_from_demos(const storage::JobRow& job, const DemoSetJob& in, const JobOutcome& out) {
  const Json learned = parse_json_text(out.payload, "skill");
  const Skill mean = skill_from_json(learned.at("skill"));
  storage::NewVersion v;
  v.demo_id = in.first.id;
  v.params = to_json(mean.params).dump();
  v.params_digest = demo_set_params_digest(job.params.value_or("{}"), in.set);
  v.skill_json = learned.at("skill").dump();
  v.digest = sha256_hex(v.skill_json);
  v.quality = learned.at("quality").dump();
  Json lineage = demo_lineage(in.first);
  lineage["demos"] = in.lineage_demos;
  v.lineage = dump_json(lineage);
  v.distribution = learned.at("distribution").dump();
  v.demo_ids = in.set.demos;
  return v;
}

}  // namespace mimic::server
