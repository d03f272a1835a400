// SqlStore: API tokens.
#include "storage/sql/sql_store_internal.hpp"

namespace mimic::storage {

TokenRow SqlStore::create_token(const std::string& id, const std::string& name, const std::string& scope,
                                const std::string& secret_sha256) {
  auto c = connection();
  auto r = c->query(std::string("INSERT INTO tokens (id, name, scope, secret_sha256) VALUES ($1, $2, $3, $4) "
                                "ON CONFLICT (id) DO NOTHING RETURNING ") + rows::kToken.columns,
                    {id, name, scope, secret_sha256});
  if (r.empty()) throw Conflict("token " + id + " exists");
  return rows::read_row(r, 0, rows::kToken);
}

std::vector<TokenRow> SqlStore::tokens() {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kToken.columns + " FROM tokens ORDER BY " + d_.token_order);
  return rows::read_rows(r, rows::kToken);
}

std::optional<TokenRow> SqlStore::token(const std::string& id) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kToken.columns + " FROM tokens WHERE id = $1", {id});
  if (r.empty()) return std::nullopt;
  return rows::read_row(r, 0, rows::kToken);
}

TokenRow SqlStore::revoke_token(const std::string& id) {
  auto c = connection();
  // COALESCE: a token revoked before keeps its first revocation time.
  auto r = c->query(std::string("UPDATE tokens SET revoked_at = COALESCE(revoked_at, ") + d_.now +
                        ") WHERE id = $1 RETURNING " + rows::kToken.columns,
                    {id});
  if (r.empty()) throw NotFound("token " + id + " does not exist");
  return rows::read_row(r, 0, rows::kToken);
}

}  // namespace mimic::storage
