// SqlStore: versions learned from several demos and their distributions (docs/promp.md).
#include "storage/sql/sql_store_internal.hpp"

namespace mimic::storage {

VersionRow SqlStore::add_distribution_version(const std::string& lib, const std::string& skill, const NewVersion& v,
                                              const std::vector<std::int64_t>& demo_ids, const std::string& document) {
  const auto forget = changing_resolutions();  // a new latest version
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  if (c->query("SELECT 1 FROM libraries WHERE name = $1", {lib}).empty())
    throw NotFound("library '" + lib + "' does not exist");
  c->query("INSERT INTO skills (library, name) VALUES ($1, $2) ON CONFLICT DO NOTHING", {lib, skill});
  // The skill's row locked, as finish_learning does: each version its own number.
  c->query(std::string("SELECT 1 FROM skills WHERE library = $1 AND name = $2") + d_.lock_rows, {lib, skill});
  std::int64_t number = 0;
  if (auto e = c->query("SELECT number FROM versions WHERE library = $1 AND skill = $2 AND demo_id = $3 AND params_digest = $4",
                        {lib, skill, v.demo_id, v.params_digest});
      !e.empty())
    number = e.integer(0, 0);
  if (number == 0) {
    number = c->query("SELECT COALESCE(MAX(number), 0) + 1 FROM versions WHERE library = $1 AND skill = $2", {lib, skill})
                 .integer(0, 0);
    c->query("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage) "
             "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
             {lib, skill, number, v.demo_id, v.params, v.params_digest, v.skill_json, v.digest, v.quality, v.lineage});
    c->query("INSERT INTO version_distributions (library, skill, version, document) VALUES ($1, $2, $3, $4)",
             {lib, skill, number, document});
    for (std::size_t i = 0; i < demo_ids.size(); ++i)
      c->query("INSERT INTO version_demos (library, skill, version, position, demo_id) VALUES ($1, $2, $3, $4, $5)",
               {lib, skill, number, static_cast<std::int64_t>(i), demo_ids[i]});
  }
  auto r = c->query(std::string("SELECT ") + rows::kVersion.columns +
                        " FROM versions WHERE library = $1 AND skill = $2 AND number = $3",
                    {lib, skill, number});
  VersionRow out = rows::version(r, 0);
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

}  // namespace mimic::storage
