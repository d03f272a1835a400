#pragma once
// A thin RAII layer over the SQLite C API: connections, prepared statements with typed binds
// (the only way values reach SQL: no statement is ever built from user input), and
// transactions that roll back unless committed.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

#include "storage/skill_store.hpp"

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

class Database {
 public:
  explicit Database(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  void exec(const char* sql);  // trusted, constant SQL only (migrations, pragmas)
  Statement prepare(std::string_view sql) { return Statement(db_, sql); }
  // For statements on hot paths: compiled once per connection and kept. The same SQL must not be
  // in use twice at once on one connection.
  Statement prepare_cached(const std::string& sql);
  std::int64_t last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
  int changes() const { return sqlite3_changes(db_); }

 private:
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, sqlite3_stmt*> cache_;
};

// BEGIN IMMEDIATE (takes the write lock up front, so busy_timeout applies) ... COMMIT; rolls
// back in the destructor when commit() was not reached.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

[[noreturn]] void throw_sqlite(sqlite3* db, int rc, const char* what);

}  // namespace mimic::storage
