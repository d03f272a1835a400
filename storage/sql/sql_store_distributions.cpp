// SqlStore: versions learned from several demos and their distributions (docs/promp.md).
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

}  // namespace mimic::storage
