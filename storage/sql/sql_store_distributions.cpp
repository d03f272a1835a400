// SqlStore: versions learned from several demos, their distributions and their demos (docs/promp.md).
#include "storage/sql/sql_store_internal.hpp"

namespace mimic::storage {

VersionRow SqlStore::add_distribution_version(const std::string& lib, const std::string& skill, const NewVersion& v,
                                              const std::vector<std::int64_t>& demo_ids, const std::string& document) {
  const auto forget = changing_resolutions();  // a new latest version
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const rows::NumberedVersion n = rows::number_version(*c, d_, lib, skill, v);  // as finish_learning numbers it
  const std::int64_t number = n.number;
  if (n.inserted) rows::insert_distribution(*c, lib, skill, number, document, demo_ids);
  VersionRow out = rows::version_numbered(*c, lib, skill, number);
  tx.commit();
  return out;
}

std::optional<std::string> SqlStore::version_distribution(const std::string& lib, const std::string& skill, std::int64_t n) {
  auto c = connection();
  auto r = c->query("SELECT document FROM version_distributions WHERE library = $1 AND skill = $2 AND version = $3",
                    {lib, skill, n});
  if (r.empty()) return std::nullopt;
  return r.text(0, 0);
}

std::map<std::int64_t, std::vector<std::int64_t>> SqlStore::version_demos(const std::string& lib, const std::string& skill,
                                                                          std::int64_t first, std::int64_t last) {
  auto c = connection();
  // One row per demo of several (by position), or one with none beside the version's own demo.
  const auto r = c->query("SELECT v.number, v.demo_id, d.demo_id FROM versions v LEFT JOIN version_demos d "
                          "ON d.library = v.library AND d.skill = v.skill AND d.version = v.number "
                          "WHERE v.library = $1 AND v.skill = $2 AND v.number BETWEEN $3 AND $4 ORDER BY v.number, d.position",
                          {lib, skill, first, last});
  std::map<std::int64_t, std::vector<std::int64_t>> out;
  for (int i = 0; i < r.size(); ++i) {
    std::vector<std::int64_t>& ids = out[r.integer(i, 0)];
    if (!r.is_null(i, 2)) ids.push_back(r.integer(i, 2));
    else if (!r.is_null(i, 1)) ids.push_back(r.integer(i, 1));  // from one demo (imported: none)
  }
  return out;
}

std::vector<std::int64_t> SqlStore::version_demos(const std::string& lib, const std::string& skill, std::int64_t n) {
  auto found = version_demos(lib, skill, n, n);
  if (found.empty()) {
    version(lib, skill, n);  // its NotFound names what is missing (the library, the skill or the version)
    throw NotFound("skill '" + lib + "/" + skill + "' has no version " + std::to_string(n));
  }
  return std::move(found.begin()->second);
}

}  // namespace mimic::storage
