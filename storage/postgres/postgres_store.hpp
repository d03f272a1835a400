#pragma once
// The PostgreSQL backend of SkillStore (--database postgresql://...): many mimicd instances on one
// database (docs/postgresql.md). The store is SqlStore's, with PostgreSQL's dialect
// (storage/postgres/postgres_store.cpp): a pool of connections, each query one round trip with its values
// bound, a dropped connection reconnected on its next use; what requests resolve to is kept in
// memory until the database announces a change (storage/postgres/postgres_resolutions.hpp).
#include <string>

#include "storage/postgres/postgres.hpp"
#include "storage/sql/sql_store.hpp"

namespace mimic::storage {

class PgResolutions;

class PgStore final : public SqlStore {
 public:
  // Connects (`connections` at most), and migrates the database (one instance at a time).
  explicit PgStore(const std::string& url, int connections = 8);
  // True while this store hears the database's change notifications (and so keeps resolutions).
  bool hears_changes();

 private:
  PgResolutions* listener_;  // what SqlStore keeps its resolutions in
};

// The schema version a database this build creates is at (its table schema_version).
int latest_postgres_schema_version();

}  // namespace mimic::storage
