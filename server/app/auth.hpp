#pragma once
// Who may do what (docs/api.md#tokens). With --token set, requests carry a bearer token: the
// admin token given at start (it bootstraps the others), or one made with POST /v1/tokens, whose
// secret only the client keeps (the database holds its sha256). Each token has a scope: read
// (reads; needed only with --token-for-reads), write (reads and writes), admin (all of that and
// the tokens themselves). Without --token every request is allowed.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "storage/skill_store.hpp"

namespace mimic::server {

enum class Scope { read = 0, write = 1, admin = 2 };
std::optional<Scope> parse_scope(std::string_view s);
const char* to_string(Scope s);

class Authenticator {
 public:
  Authenticator(storage::SkillStore& store, std::string admin_token);
  bool enabled() const { return enabled_; }
  // The scope an Authorization header value grants; none for a missing, malformed, unknown or
  // revoked token. The scheme is case-insensitive (RFC 9110, 11.1), the token is not.
  std::optional<Scope> scope_of(std::string_view authorization);

  struct Issued {
    storage::TokenRow row;
    std::string token;  // "mimic_<id>_<secret>": shown once, never stored
  };
  Issued issue(const std::string& name, Scope scope);
  storage::TokenRow revoke(const std::string& id);

  // A token looked up is trusted for this long before it is read again: a revocation takes
  // effect at once on the instance that made it, within this on the others.
  static constexpr std::chrono::seconds kRecheck{5};

 private:
  struct Known {
    storage::TokenRow row;
    std::chrono::steady_clock::time_point read_at;
  };
  std::optional<storage::TokenRow> lookup(const std::string& id);

  storage::SkillStore& store_;
  bool enabled_;
  std::string admin_sha256_;
  std::mutex mutex_;
  std::unordered_map<std::string, Known> known_;
  std::uint64_t revocations_ = 0;  // counts revocations here: a look-up racing one keeps nothing
};

}  // namespace mimic::server
