#include "storage/sql/sql.hpp"

#include <charconv>

#include "storage/skill_store.hpp"

namespace mimic::storage {

const std::optional<std::string>& SqlRows::cell(int row, int col) const {
  return cells_.at(static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(col));
}

std::int64_t SqlRows::integer(int row, int col) const {
  const std::string& v = cell(row, col).value_or("");
  std::int64_t out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size())
    throw StoreError(StoreError::Kind::other, "not an integer in a result: '" + v + "'");
  return out;
}

std::optional<std::int64_t> SqlRows::optional_integer(int row, int col) const {
  if (is_null(row, col)) return std::nullopt;
  return integer(row, col);
}

SqlTransaction::SqlTransaction(SqlConnection& c, const char* begin) : c_(c) { c_.exec(begin); }

SqlTransaction::~SqlTransaction() {
  if (done_) return;
  try {
    c_.exec("ROLLBACK");
  } catch (...) {  // a connection that cannot roll back has lost the transaction already
  }
}

void SqlTransaction::commit() {
  c_.exec("COMMIT");
  done_ = true;
}

}  // namespace mimic::storage
