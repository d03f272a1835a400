#include "storage/sqlite/sqlite.hpp"

#include <cstdlib>
#include <type_traits>
#include <variant>

namespace mimic::storage {

void throw_sqlite(sqlite3* db, int rc, const char* what) {
  const int ext = db ? sqlite3_extended_errcode(db) : rc;
  throw SqliteError(ext, std::string(what) + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  const int rc = sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) throw_sqlite(db, rc, "prepare");
}

Statement::~Statement() {
  if (owned_) {
    sqlite3_finalize(stmt_);
  } else {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
}

Database::Compiled& Database::compiled(std::string_view sql) {
  const std::string key(sql);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &stmt, nullptr);
  if (rc != SQLITE_OK) throw_sqlite(db_, rc, "prepare");
  const int n = sqlite3_bind_parameter_count(stmt);
  Compiled c{stmt, std::vector<int>(static_cast<std::size_t>(n), 0)};
  for (int i = 1; i <= n; ++i) {
    const char* name = sqlite3_bind_parameter_name(stmt, i);
    const int k = name && name[0] == '$' ? std::atoi(name + 1) : 0;
    if (k < 1 || k > n || c.index[static_cast<std::size_t>(k - 1)] != 0) {
      // The message first: `name` is the statement's, freed with it.
      std::string message = "prepare: parameters are $1..$" + std::to_string(n) + ", not " + (name ? name : "?") + ": " + key;
      sqlite3_finalize(stmt);
      throw SqliteError(SQLITE_MISUSE, message);
    }
    c.index[static_cast<std::size_t>(k - 1)] = i;
  }
  return cache_.emplace(key, c).first->second;
}

SqlRows Database::query(std::string_view sql, std::initializer_list<SqlArg> args) {
  Compiled& c = compiled(sql);
  if (args.size() != c.index.size())
    throw SqliteError(SQLITE_MISUSE, "query: " + std::to_string(args.size()) + " values for " +
                                         std::to_string(c.index.size()) + " parameters: " + std::string(sql));
  Statement st(db_, c.stmt);  // reset when done
  int k = 0;
  for (const SqlArg& a : args) {
    const int i = c.index[static_cast<std::size_t>(k++)];
    std::visit([&](const auto& v) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) st.bind_null(i);
      else st.bind(i, v);
    }, a.value);
  }
  const int columns = sqlite3_column_count(c.stmt);
  std::vector<std::optional<std::string>> cells;
  while (st.step())
    for (int col = 0; col < columns; ++col) cells.push_back(st.optional_text(col));
  return SqlRows(columns, std::move(cells), sqlite3_stmt_readonly(c.stmt) ? 0 : sqlite3_changes(db_));
}

void Database::refuse(const std::string& message) const { throw SqliteError(SQLITE_ERROR, message); }

Statement& Statement::bind(int i, std::int64_t v) {
  if (const int rc = sqlite3_bind_int64(stmt_, i, v); rc != SQLITE_OK) throw_sqlite(db_, rc, "bind");
  return *this;
}
Statement& Statement::bind(int i, double v) {
  if (const int rc = sqlite3_bind_double(stmt_, i, v); rc != SQLITE_OK) throw_sqlite(db_, rc, "bind");
  return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
  const int rc = sqlite3_bind_text64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) throw_sqlite(db_, rc, "bind");
  return *this;
}
Statement& Statement::bind_null(int i) {
  if (const int rc = sqlite3_bind_null(stmt_, i); rc != SQLITE_OK) throw_sqlite(db_, rc, "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw_sqlite(db_, rc, "step");
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
std::int64_t Statement::integer(int c) const { return sqlite3_column_int64(stmt_, c); }
double Statement::real(int c) const { return sqlite3_column_double(stmt_, c); }
std::string Statement::text(int c) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, c));
  return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c))) : std::string();
}
std::optional<std::string> Statement::optional_text(int c) const {
  if (is_null(c)) return std::nullopt;
  return text(c);
}
std::optional<std::int64_t> Statement::optional_integer(int c) const {
  if (is_null(c)) return std::nullopt;
  return integer(c);
}

Database::Database(const std::string& path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                                 nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    throw SqliteError(rc, "cannot open database " + path + ": " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 10000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA foreign_keys=ON");
  exec("PRAGMA synchronous=NORMAL");  // WAL + NORMAL: durable across process crashes
}

Database::~Database() {
  for (auto& [sql, c] : cache_) sqlite3_finalize(c.stmt);
  sqlite3_close_v2(db_);
}

void Database::exec(const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw SqliteError(sqlite3_extended_errcode(db_), msg);
  }
}

}  // namespace mimic::storage
