#pragma once
// What the store asks of a SQL database, whichever it is: a value to bind (SqlArg), the rows a
// statement returned (SqlRows), a connection (SqlConnection: storage/sqlite/sqlite.hpp and
// storage/postgres/postgres.hpp implement it over the C APIs) and a transaction. Values reach SQL only as
// bound parameters, written $1, $2, ... in every dialect: no statement is ever built from input.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mimic::storage {

// One bound value: NULL, an integer, a real or text. It refers to the caller's text, so it is made
// for the argument list of one call and kept no longer.
struct SqlArg {
  std::variant<std::monostate, std::int64_t, double, std::string_view> value;
  SqlArg(std::nullopt_t) {}
  SqlArg(std::int64_t v) : value(v) {}
  SqlArg(int v) : value(std::int64_t{v}) {}
  SqlArg(double v) : value(v) {}
  SqlArg(std::string_view v) : value(v) {}
  SqlArg(const std::string& v) : value(std::string_view(v)) {}
  SqlArg(const char* v) : value(std::string_view(v)) {}
  template <class T>
  SqlArg(const std::optional<T>& v) {
    if (v) value = SqlArg(*v).value;
  }
};

// Every row a statement returned, read by (row, column) from 0; each value as its text.
class SqlRows {
 public:
  SqlRows() = default;
  SqlRows(int columns, std::vector<std::optional<std::string>> cells, std::int64_t affected)
      : columns_(columns), cells_(std::move(cells)), affected_(affected) {}
  int size() const { return columns_ == 0 ? 0 : static_cast<int>(cells_.size()) / columns_; }
  bool empty() const { return size() == 0; }
  // Rows changed by an INSERT, UPDATE or DELETE.
  std::int64_t affected() const { return affected_; }
  bool is_null(int row, int col) const { return !cell(row, col); }
  std::string text(int row, int col) const { return cell(row, col).value_or(""); }
  std::int64_t integer(int row, int col) const;  // throws StoreError for a value that is none
  std::optional<std::string> optional_text(int row, int col) const { return cell(row, col); }
  std::optional<std::int64_t> optional_integer(int row, int col) const;

 private:
  const std::optional<std::string>& cell(int row, int col) const;
  int columns_ = 0;
  std::vector<std::optional<std::string>> cells_;  // row by row
  std::int64_t affected_ = 0;
};

class SqlConnection {
 public:
  virtual ~SqlConnection() = default;
  // One statement with its parameters $1..$n, compiled once per connection and kept; its rows.
  virtual SqlRows query(std::string_view sql, std::initializer_list<SqlArg> args = {}) = 0;
  // Statements without parameters, several allowed (migrations, BEGIN, COMMIT).
  virtual void exec(const char* sql) = 0;
  // Before a pooled connection is used again: reconnects one whose session ended (PostgreSQL).
  virtual void reset_if_broken() {}
  // Throws this backend's own StoreError (of kind other) saying `message`.
  [[noreturn]] virtual void refuse(const std::string& message) const = 0;
};

// `begin` now (the dialect's BEGIN for what the transaction does); ROLLBACK in the destructor
// unless commit() ran.
class SqlTransaction {
 public:
  explicit SqlTransaction(SqlConnection& c, const char* begin = "BEGIN");
  ~SqlTransaction();
  SqlTransaction(const SqlTransaction&) = delete;
  SqlTransaction& operator=(const SqlTransaction&) = delete;
  void commit();

 private:
  SqlConnection& c_;
  bool done_ = false;
};

}  // namespace mimic::storage
