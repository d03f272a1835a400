#include "server/routes/imported_report.hpp"

#include "core/error.hpp"
#include "core/json/json_reader.hpp"

namespace mimic::server {

void check_imported_report(const Json& quality, const Json& lineage, const Json* distribution, const std::string& path) {
  using json_detail::index;
  using json_detail::join;
  const std::string qp = join(path, "quality"), lp = join(path, "lineage");
  if (!quality.is_object()) throw InputError(qp, "must be an object");
  if (!lineage.is_object()) throw InputError(lp, "must be an object");
  std::size_t inputs = 0;
  bool several = false;
  if (lineage.contains("demos")) {
    const Json& demos = lineage["demos"];
    if (!demos.is_array()) throw InputError(join(lp, "demos"), "must be an array");
    for (std::size_t i = 0; i < demos.size(); ++i)
      if (!demos[i].is_object()) throw InputError(index(join(lp, "demos"), i), "must be an object");
    inputs = demos.size();
    several = true;
  }
  if (quality.contains("distribution")) {
    const std::string dp = join(qp, "distribution");
    const Json& d = quality["distribution"];
    if (!d.is_object() || !d.contains("per_demo") || !d["per_demo"].is_array())
      throw InputError(dp, "must be an object with per_demo, a row per demo (docs/promp.md)");
    const Json& rows = d["per_demo"];
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string rp = index(join(dp, "per_demo"), i);
      if (!rows[i].is_object()) throw InputError(rp, "must be an object");
      for (const char* key : {"used", "outlier"})
        if (!rows[i].contains(key) || !rows[i][key].is_boolean()) throw InputError(join(rp, key), "must be a boolean");
    }
    if (several && rows.size() != inputs)
      throw InputError(join(dp, "per_demo"), "has " + std::to_string(rows.size()) + " rows for " + std::to_string(inputs) +
                                                 " demos in lineage.demos");
    inputs = rows.size();
    several = true;
  }
  if (distribution && distribution->contains("aligned")) {
    const std::size_t aligned = (*distribution)["aligned"]["demos"].size();  // checked by promp_from_json
    if (!several || aligned != inputs)
      throw InputError(join(join(path, "distribution"), "aligned"),
                       "has " + std::to_string(aligned) + " demos, not one per demo of the version's report (" +
                           std::to_string(inputs) + ")");
  }
}

}  // namespace mimic::server
