#pragma once
// A thin RAII layer over libpq: a connection (a SqlConnection, storage/sql/sql.hpp) whose queries'
// values are always bound parameters ($1, $2, ...; no statement is ever built from user input).
// libpq rather than libpqxx or SOCI: docs/libraries.md says why.
#include <libpq-fe.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <unordered_map>

#include "storage/skill_store.hpp"
#include "storage/sql/sql.hpp"

namespace mimic::storage {

// What PostgreSQL reported, by SQLSTATE; its kind says how the server answers it.
class PgError : public StoreError {
 public:
  PgError(const std::string& sqlstate, const std::string& what);
  const std::string& sqlstate() const { return sqlstate_; }

 private:
  std::string sqlstate_;
};

class PgConnection final : public SqlConnection {
 public:
  // `options`: libpq connection keywords on top of the URL's (e.g. keepalives_idle).
  explicit PgConnection(const std::string& url, std::initializer_list<std::pair<const char*, const char*>> options = {});
  ~PgConnection() override;
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // One statement with its parameters (text format), prepared on this connection at its first use.
  SqlRows query(std::string_view sql, std::initializer_list<SqlArg> args = {}) override;
  void exec(const char* sql) override;
  // Before a connection is used again: reconnects when its session ended (a dropped connection,
  // or one the server closed while it sat idle); throws PgError of kind unavailable when it cannot.
  void reset_if_broken() override;
  [[noreturn]] void refuse(const std::string& message) const override;
  // For a connection that ran LISTEN: waits up to timeout_ms for notifications; how many came
  // (0 on a timeout). Throws PgError of kind unavailable when the connection is gone.
  int wait_for_notifications(int timeout_ms);

 private:
  [[noreturn]] void fail(PGresult* r, std::string_view what);
  // run(), and once more after a reconnect when the connection had dropped and the statement may
  // safely run again; a result that succeeded, or throws.
  template <class Run>
  PGresult* run_once_more_if_dropped(std::string_view sql, Run run, std::string_view what);
  PGconn* conn_;
  std::unordered_map<std::string, std::string> prepared_;  // SQL -> its prepared statement's name
};

}  // namespace mimic::storage
