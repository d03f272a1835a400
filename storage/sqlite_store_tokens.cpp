// SqliteStore: API tokens.
#include "storage/sqlite_store_internal.hpp"

namespace mimic::storage {
namespace {

TokenRow token_row(const Statement& st) {
  return {st.text(0), st.text(1), st.text(2), st.text(3), st.text(4), st.optional_text(5)};
}

std::optional<TokenRow> find_token(Database& db, const std::string& id) {
  auto st = db.prepare(std::string("SELECT ") + rows::kTokenColumns + " FROM tokens WHERE id = ?");
  st.bind(1, id);
  if (!st.step()) return std::nullopt;
  return token_row(st);
}

}  // namespace

TokenRow SqliteStore::create_token(const std::string& id, const std::string& name, const std::string& scope,
                                   const std::string& secret_sha256) {
  auto db = connection();
  Transaction tx(*db);
  if (find_token(*db, id)) throw Conflict("token " + id + " exists");
  db->prepare("INSERT INTO tokens (id, name, scope, secret_sha256) VALUES (?, ?, ?, ?)")
      .bind(1, id).bind(2, name).bind(3, scope).bind(4, secret_sha256).run();
  auto row = find_token(*db, id);
  tx.commit();
  return *row;
}

std::vector<TokenRow> SqliteStore::tokens() {
  auto db = connection();
  // rowid: the order they were issued in.
  auto st = db->prepare(std::string("SELECT ") + rows::kTokenColumns + " FROM tokens ORDER BY rowid");
  std::vector<TokenRow> out;
  while (st.step()) out.push_back(token_row(st));
  return out;
}

std::optional<TokenRow> SqliteStore::token(const std::string& id) {
  auto db = connection();
  return find_token(*db, id);
}

TokenRow SqliteStore::revoke_token(const std::string& id) {
  auto db = connection();
  Transaction tx(*db);
  db->prepare(std::string("UPDATE tokens SET revoked_at = COALESCE(revoked_at, ") + rows::kNow + ") WHERE id = ?")
      .bind(1, id).run();
  auto row = find_token(*db, id);
  if (!row) throw NotFound("token " + id + " does not exist");
  tx.commit();
  return *row;
}

}  // namespace mimic::storage
