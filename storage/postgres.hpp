#pragma once
// A thin RAII layer over libpq, the shape of storage/sqlite.hpp: connections, queries whose
// values are always bound parameters ($1, $2, ...; no statement is ever built from user input),
// and transactions that roll back unless committed. libpq rather than libpqxx:
// docs/libraries.md says why.
#include <libpq-fe.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <unordered_map>

#include "storage/skill_store.hpp"

namespace mimic::storage {

// What PostgreSQL reported, by SQLSTATE; its kind says how the server answers it.
class PgError : public StoreError {
 public:
  PgError(const std::string& sqlstate, const std::string& what);
  const std::string& sqlstate() const { return sqlstate_; }

 private:
  std::string sqlstate_;
};

// One bound value: text (PostgreSQL casts it to the column's type), or NULL.
struct PgArg {
  std::optional<std::string> text;
  PgArg(std::nullopt_t) {}
  PgArg(std::string_view v) : text(std::string(v)) {}
  PgArg(const std::string& v) : text(v) {}
  PgArg(const char* v) : text(std::string(v)) {}
  PgArg(std::int64_t v) : text(std::to_string(v)) {}
  PgArg(int v) : text(std::to_string(v)) {}
  PgArg(const std::optional<std::string>& v) : text(v) {}
  PgArg(const std::optional<std::int64_t>& v) {
    if (v) text = std::to_string(*v);
  }
};

class PgRows {
 public:
  explicit PgRows(PGresult* r) : result_(r, &PQclear) {}
  int size() const { return PQntuples(result_.get()); }
  bool empty() const { return size() == 0; }
  // Rows changed by an INSERT, UPDATE or DELETE.
  std::int64_t affected() const;
  bool is_null(int row, int col) const { return PQgetisnull(result_.get(), row, col) != 0; }
  std::string text(int row, int col) const { return PQgetvalue(result_.get(), row, col); }
  std::int64_t integer(int row, int col) const;
  std::optional<std::string> optional_text(int row, int col) const;
  std::optional<std::int64_t> optional_integer(int row, int col) const;

 private:
  std::unique_ptr<PGresult, void (*)(PGresult*)> result_;
};

class PgConnection {
 public:
  // `options`: libpq connection keywords on top of the URL's (e.g. keepalives_idle).
  explicit PgConnection(const std::string& url, std::initializer_list<std::pair<const char*, const char*>> options = {});
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // One statement with its parameters (text format), prepared on this connection at its first use.
  PgRows query(std::string_view sql, std::initializer_list<PgArg> args = {});
  // Statements without parameters, several allowed (migrations, BEGIN, COMMIT).
  void exec(const char* sql);
  // Before a connection is used again: reconnects when its session ended (a dropped connection,
  // or one the server closed while it sat idle); throws PgError of kind unavailable when it cannot.
  void reset_if_broken();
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

// BEGIN now; ROLLBACK in the destructor unless commit() ran.
class PgTransaction {
 public:
  explicit PgTransaction(PgConnection& c);
  ~PgTransaction();
  PgTransaction(const PgTransaction&) = delete;
  PgTransaction& operator=(const PgTransaction&) = delete;
  void commit();

 private:
  PgConnection& c_;
  bool done_ = false;
};

}  // namespace mimic::storage
