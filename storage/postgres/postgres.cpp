#include "storage/postgres/postgres.hpp"

#include <poll.h>

#include <charconv>
#include <type_traits>
#include <variant>
#include <vector>

namespace mimic::storage {
namespace {

// SQLSTATE classes (PostgreSQL manual, appendix A) to what the server can tell a client.
StoreError::Kind kind_of(const std::string& state) {
  using Kind = StoreError::Kind;
  if (state.rfind("08", 0) == 0) return Kind::unavailable;  // connection exceptions
  if (state == "57P01" || state == "57P02" || state == "57P03") return Kind::unavailable;  // shutting down, starting
  if (state == "40001" || state == "40P01" || state == "55P03") return Kind::busy;  // serialization, deadlock, lock
  if (state == "53300") return Kind::busy;  // too many connections
  if (state == "53100") return Kind::full;  // disk full
  if (state == "25006") return Kind::unavailable;  // read-only transaction (a standby, or read-only by setting)
  return Kind::other;
}

// libpq's messages span lines (a cause, then a hint); one line for a log or a terminal.
std::string one_line(std::string msg) {
  std::string out;
  for (std::size_t i = 0; i < msg.size(); ++i) {
    if (msg[i] == '\n' || msg[i] == '\t' || msg[i] == '\r') {
      while (i + 1 < msg.size() && (msg[i + 1] == '\n' || msg[i + 1] == '\t' || msg[i + 1] == ' ')) ++i;
      if (i + 1 < msg.size()) out += "; ";
    } else {
      out += msg[i];
    }
  }
  return out;
}

}  // namespace

PgError::PgError(const std::string& sqlstate, const std::string& what)
    : StoreError(kind_of(sqlstate), what), sqlstate_(sqlstate) {}

PgConnection::PgConnection(const std::string& url, std::initializer_list<std::pair<const char*, const char*>> options) {
  // The URL as libpq's "dbname" (expanded), then the options, which override what it says.
  std::vector<const char*> keys{"dbname"}, values{url.c_str()};
  for (const auto& [k, v] : options) {
    keys.push_back(k);
    values.push_back(v);
  }
  keys.push_back(nullptr);
  values.push_back(nullptr);
  conn_ = PQconnectdbParams(keys.data(), values.data(), 1);
  if (PQstatus(conn_) != CONNECTION_OK) {
    const std::string msg = conn_ ? PQerrorMessage(conn_) : "out of memory";
    PQfinish(conn_);
    // The message names host and port; the URL itself may hold a password.
    throw PgError("08001", "cannot connect to PostgreSQL: " + one_line(msg));
  }
  // Notices (e.g. "relation already exists, skipping") are not the server's log material.
  PQsetNoticeProcessor(conn_, [](void*, const char*) {}, nullptr);
}

PgConnection::~PgConnection() { PQfinish(conn_); }

void PgConnection::fail(PGresult* r, std::string_view what) {
  std::string state = "08006";  // no result: the connection is gone
  std::string msg = PQerrorMessage(conn_);
  if (r) {
    if (const char* s = PQresultErrorField(r, PG_DIAG_SQLSTATE)) state = s;
    msg = PQresultErrorMessage(r);
    PQclear(r);
  }
  if (PQstatus(conn_) == CONNECTION_BAD) state = "08006";
  msg = std::string(what) + ": " + one_line(msg);
  if (state == "23505") throw Conflict(msg);  // a unique key raced by another writer
  throw PgError(state, msg);
}

namespace {

// A statement that may run again after a reconnect: a BEGIN, or a read outside a transaction. A
// pooled connection whose server restarted fails its first statement without running it; a write
// outside a transaction is not retried (it may have committed before the reply was lost).
bool retryable(PGconn* c, std::string_view sql) {
  return PQtransactionStatus(c) == PQTRANS_IDLE && (sql == "BEGIN" || sql.rfind("SELECT ", 0) == 0);
}

bool succeeded(PGresult* r) {
  const auto status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  return status == PGRES_TUPLES_OK || status == PGRES_COMMAND_OK;
}

}  // namespace

template <class Run>
PGresult* PgConnection::run_once_more_if_dropped(std::string_view sql, Run run, std::string_view what) {
  const bool again = retryable(conn_, sql);
  PGresult* r = run();
  if (succeeded(r)) return r;
  if (again && PQstatus(conn_) == CONNECTION_BAD) {
    PQclear(r);
    reset_if_broken();
    r = run();
    if (succeeded(r)) return r;
  }
  fail(r, what);
}

// Every statement is prepared on its connection the first time it runs there (PostgreSQL then
// parses and plans it once per session, as Database::query does for SQLite), under a name of its own.
SqlRows PgConnection::query(std::string_view sql, std::initializer_list<SqlArg> args) {
  std::vector<std::string> texts;  // the values as text (PostgreSQL casts them to the columns' types)
  std::vector<const char*> values;
  texts.reserve(args.size());
  for (const SqlArg& a : args) {
    std::visit([&](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::monostate>) texts.emplace_back();
      else if constexpr (std::is_same_v<T, std::string_view>) texts.emplace_back(v);
      else {
        char buffer[32];
        texts.emplace_back(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
      }
    }, a.value);
    values.push_back(std::holds_alternative<std::monostate>(a.value) ? nullptr : texts.back().c_str());
  }
  const int n = static_cast<int>(values.size());
  const std::string statement(sql);
  PGresult* r = run_once_more_if_dropped(sql, [&]() -> PGresult* {
    auto it = prepared_.find(statement);
    if (it == prepared_.end()) {
      std::string name = "mimic_" + std::to_string(prepared_.size());
      PGresult* p = PQprepare(conn_, name.c_str(), statement.c_str(), n, nullptr);
      if (!succeeded(p)) return p;
      PQclear(p);
      it = prepared_.emplace(statement, std::move(name)).first;
    }
    return PQexecPrepared(conn_, it->second.c_str(), n, values.data(), nullptr, nullptr, 0);
  }, "query");
  const int rows = PQntuples(r), columns = PQnfields(r);
  std::vector<std::optional<std::string>> cells;
  cells.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns));
  for (int i = 0; i < rows; ++i)
    for (int c = 0; c < columns; ++c)
      cells.push_back(PQgetisnull(r, i, c) ? std::nullopt
                                           : std::optional<std::string>(std::in_place, PQgetvalue(r, i, c),
                                                                        static_cast<std::size_t>(PQgetlength(r, i, c))));
  const char* affected = PQcmdTuples(r);
  SqlRows out(columns, std::move(cells), *affected ? std::stoll(affected) : 0);
  PQclear(r);
  return out;
}

void PgConnection::refuse(const std::string& message) const { throw PgError("XX000", message); }

void PgConnection::exec(const char* sql) {
  PQclear(run_once_more_if_dropped(sql, [&] { return PQexec(conn_, sql); }, "exec"));
}

void PgConnection::reset_if_broken() {
  // An idle connection has nothing to read, unless its server ended the session (a restart, an
  // administrator): then its last words and the close are waiting, and reading them marks the
  // connection bad here, before any statement is sent on it.
  // (The notice and the close may take two reads: libpq sees the end only on a read that
  // returns nothing.)
  for (int reads = 0; reads < 4 && PQstatus(conn_) == CONNECTION_OK && PQtransactionStatus(conn_) == PQTRANS_IDLE; ++reads) {
    pollfd fd{PQsocket(conn_), POLLIN, 0};
    if (fd.fd < 0 || ::poll(&fd, 1, 0) <= 0) break;
    PQconsumeInput(conn_);
  }
  if (PQstatus(conn_) == CONNECTION_OK) return;
  prepared_.clear();  // they were the old session's
  PQreset(conn_);
  if (PQstatus(conn_) != CONNECTION_OK) {
    const std::string msg = PQerrorMessage(conn_);
    throw PgError("08006", "PostgreSQL connection lost: " + one_line(msg));
  }
}

int PgConnection::wait_for_notifications(int timeout_ms) {
  pollfd fd{PQsocket(conn_), POLLIN, 0};
  if (fd.fd < 0) throw PgError("08006", "PostgreSQL connection lost: no socket");
  if (::poll(&fd, 1, timeout_ms) < 0) return 0;  // a signal: the caller waits again
  if (fd.revents != 0 && (PQconsumeInput(conn_) == 0 || PQstatus(conn_) == CONNECTION_BAD))
    throw PgError("08006", "PostgreSQL connection lost: " + one_line(PQerrorMessage(conn_)));
  int n = 0;
  while (PGnotify* note = PQnotifies(conn_)) {
    PQfreemem(note);
    ++n;
  }
  return n;
}

}  // namespace mimic::storage
