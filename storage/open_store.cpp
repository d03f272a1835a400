#include "storage/open_store.hpp"

#include <stdexcept>

#include "storage/postgres/postgres_store.hpp"
#include "storage/sqlite/sqlite_store.hpp"

namespace mimic::storage {

std::unique_ptr<SkillStore> open_store(const std::string& database_url, const std::string& sqlite_path, int connections) {
  if (database_url.empty()) return std::make_unique<SqliteStore>(sqlite_path, connections);
  if (is_postgres_url(database_url)) return std::make_unique<PgStore>(database_url, connections);
  throw std::invalid_argument("--database must be a postgresql:// URL (or none, for SQLite in the data folder)");
}

bool is_postgres_url(std::string_view url) {
  return url.rfind("postgresql://", 0) == 0 || url.rfind("postgres://", 0) == 0;
}

std::string store_kind(const std::string& database_url) { return database_url.empty() ? "sqlite" : "postgresql"; }

}  // namespace mimic::storage
