// PgStore: API tokens.
#include "storage/postgres_store_internal.hpp"

namespace mimic::storage {
namespace {

TokenRow token_row(const PgRows& r, int i) {
  return {r.text(i, 0), r.text(i, 1), r.text(i, 2), r.text(i, 3), r.text(i, 4), r.optional_text(i, 5)};
}

}  // namespace

TokenRow PgStore::create_token(const std::string& id, const std::string& name, const std::string& scope,
                               const std::string& secret_sha256) {
  auto c = connection();
  // A taken id is a unique violation: Conflict (PgConnection maps 23505).
  auto r = c->query(std::string("INSERT INTO tokens (id, name, scope, secret_sha256) VALUES ($1, $2, $3, $4) RETURNING ") +
                        rows::kTokenColumns,
                    {id, name, scope, secret_sha256});
  return token_row(r, 0);
}

std::vector<TokenRow> PgStore::tokens() {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kTokenColumns + " FROM tokens ORDER BY seq");
  std::vector<TokenRow> out;
  for (int i = 0; i < r.size(); ++i) out.push_back(token_row(r, i));
  return out;
}

std::optional<TokenRow> PgStore::token(const std::string& id) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kTokenColumns + " FROM tokens WHERE id = $1", {id});
  if (r.empty()) return std::nullopt;
  return token_row(r, 0);
}

TokenRow PgStore::revoke_token(const std::string& id) {
  auto c = connection();
  auto r = c->query(std::string("UPDATE tokens SET revoked_at = COALESCE(revoked_at, ") + pg::kNow +
                        ") WHERE id = $1 RETURNING " + rows::kTokenColumns,
                    {id});
  if (r.empty()) throw NotFound("token " + id + " does not exist");
  return token_row(r, 0);
}

}  // namespace mimic::storage
