#pragma once
// The store a server runs on: PostgreSQL for a postgresql:// (or postgres://) URL, else the
// embedded SQLite database at `sqlite_path` when no URL is given.
#include <memory>
#include <string>
#include <string_view>

#include "storage/skill_store.hpp"

namespace mimic::storage {

// Throws std::invalid_argument for a URL of another kind, StoreError when the database cannot
// be opened or migrated.
std::unique_ptr<SkillStore> open_store(const std::string& database_url, const std::string& sqlite_path, int connections);

// "postgresql://..." or "postgres://..." (libpq's URI forms).
bool is_postgres_url(std::string_view url);

// "postgresql" or "sqlite", for logs.
std::string store_kind(const std::string& database_url);

}  // namespace mimic::storage
