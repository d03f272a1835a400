#pragma once
// A thin RAII layer over the SQLite C API: a connection (a SqlConnection, storage/sql/sql.hpp) and
// prepared statements with typed binds (the only way values reach SQL: no statement is ever
// built from user input).
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "storage/skill_store.hpp"
#include "storage/sql/sql.hpp"

namespace mimic::storage {

class SqliteError : public StoreError {
 public:
  SqliteError(int code, const std::string& what) : StoreError(kind_of(code), what), code_(code) {}
  int code() const { return code_; }  // extended result code
  bool is_constraint() const { return (code_ & 0xff) == SQLITE_CONSTRAINT; }
  bool is_full() const { return (code_ & 0xff) == SQLITE_FULL; }

 private:
  static Kind kind_of(int code) {
    switch (code & 0xff) {
      case SQLITE_BUSY:
      case SQLITE_LOCKED: return Kind::busy;
      case SQLITE_FULL: return Kind::full;
      default: return Kind::other;
    }
  }

  int code_;
};

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  // A borrowed statement from a connection's cache: reset (not finalized) when done.
  Statement(sqlite3* db, sqlite3_stmt* cached) : db_(db), stmt_(cached), owned_(false) {}
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t v);
  Statement& bind(int index, int v) { return bind(index, static_cast<std::int64_t>(v)); }
  Statement& bind(int index, double v);
  Statement& bind(int index, std::string_view v);
  Statement& bind(int index, const char* v) { return bind(index, std::string_view(v)); }
  Statement& bind(int index, const std::string& v) { return bind(index, std::string_view(v)); }
  Statement& bind_null(int index);
  template <class T>
  Statement& bind(int index, const std::optional<T>& v) {
    return v ? bind(index, *v) : bind_null(index);
  }

  // True while a row is available.
  bool step();
  // Runs a statement that returns no rows.
  void run();
  void reset();

  bool is_null(int col) const;
  std::int64_t integer(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  std::optional<std::string> optional_text(int col) const;
  std::optional<std::int64_t> optional_integer(int col) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  bool owned_ = true;
};

class Database final : public SqlConnection {
 public:
  explicit Database(const std::string& path);
  ~Database() override;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  void exec(const char* sql) override;  // trusted, constant SQL only (migrations, pragmas)
  Statement prepare(std::string_view sql) { return Statement(db_, sql); }
  // $1..$n are SQLite's named parameters "$1".."$n", bound by name: each statement is compiled
  // once per connection and kept.
  SqlRows query(std::string_view sql, std::initializer_list<SqlArg> args = {}) override;
  [[noreturn]] void refuse(const std::string& message) const override;
  std::int64_t last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
  int changes() const { return sqlite3_changes(db_); }

 private:
  struct Compiled {
    sqlite3_stmt* stmt;
    std::vector<int> index;  // of $k in the statement, at k - 1
  };
  Compiled& compiled(std::string_view sql);
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, Compiled> cache_;
};

[[noreturn]] void throw_sqlite(sqlite3* db, int rc, const char* what);

}  // namespace mimic::storage
