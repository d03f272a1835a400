#include "server/app/auth.hpp"

#include <openssl/rand.h>

#include <algorithm>
#include <stdexcept>

#include "server/data/data_dir.hpp"

namespace mimic::server {
namespace {

constexpr std::size_t kIdHex = 12, kSecretHex = 64;  // 48 and 256 random bits

// Constant time in the contents: the time taken does not tell how much of a guess was right.
bool constant_time_equal(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) diff |= static_cast<unsigned>(a[i] ^ b[i]);
  return diff == 0;
}

bool is_hex(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string random_hex(std::size_t digits) {
  std::string bytes(digits / 2, '\0');
  if (RAND_bytes(reinterpret_cast<unsigned char*>(bytes.data()), static_cast<int>(bytes.size())) != 1)
    throw std::runtime_error("no random bytes for a token (OpenSSL RAND_bytes failed)");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += kHex[c >> 4];
    out += kHex[c & 15];
  }
  return out;
}

}  // namespace

std::optional<Scope> parse_scope(std::string_view s) {
  if (s == "read") return Scope::read;
  if (s == "write") return Scope::write;
  if (s == "admin") return Scope::admin;
  return std::nullopt;
}

const char* to_string(Scope s) {
  switch (s) {
    case Scope::read: return "read";
    case Scope::write: return "write";
    case Scope::admin: break;
  }
  return "admin";
}

Authenticator::Authenticator(storage::SkillStore& store, std::string admin_token)
    : store_(store), enabled_(!admin_token.empty()), admin_sha256_(enabled_ ? sha256_hex(admin_token) : "") {}

std::optional<storage::TokenRow> Authenticator::lookup(const std::string& id) {
  const auto now = std::chrono::steady_clock::now();
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    if (auto it = known_.find(id); it != known_.end() && now - it->second.read_at < kRecheck) return it->second.row;
    generation = revocations_;
  }
  auto row = store_.token(id);
  if (!row) return std::nullopt;  // unknown ids are not kept: a guesser cannot fill the map
  {
    std::lock_guard lock(mutex_);
    if (revocations_ == generation) {
      if (known_.size() > 10000) known_.clear();
      known_[id] = {*row, now};
      return row;
    }
  }
  // A revocation here since the read may postdate it: read again, and keep nothing.
  return store_.token(id);
}

std::optional<Scope> Authenticator::scope_of(std::string_view given) {
  const std::size_t space = given.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  std::string scheme(given.substr(0, space));
  std::transform(scheme.begin(), scheme.end(), scheme.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::size_t start = given.find_first_not_of(' ', space);
  if (scheme != "bearer" || start == std::string_view::npos) return std::nullopt;
  const std::string_view token = given.substr(start);
  // Digests compared, so the time taken does not depend on the admin token's length either.
  if (enabled_ && constant_time_equal(sha256_hex(token), admin_sha256_)) return Scope::admin;
  // mimic_<id>_<secret>
  constexpr std::string_view kPrefix = "mimic_";
  if (token.size() != kPrefix.size() + kIdHex + 1 + kSecretHex || !token.starts_with(kPrefix) ||
      token[kPrefix.size() + kIdHex] != '_')
    return std::nullopt;
  const std::string id(token.substr(kPrefix.size(), kIdHex));
  const std::string_view secret = token.substr(kPrefix.size() + kIdHex + 1);
  if (!is_hex(id) || !is_hex(secret)) return std::nullopt;
  const auto row = lookup(id);
  if (!row || row->revoked_at || !constant_time_equal(sha256_hex(secret), row->secret_sha256)) return std::nullopt;
  return parse_scope(row->scope);
}

Authenticator::Issued Authenticator::issue(const std::string& name, Scope scope) {
  const std::string id = random_hex(kIdHex), secret = random_hex(kSecretHex);
  Issued out{store_.create_token(id, name, to_string(scope), sha256_hex(secret)), ""};
  out.token = "mimic_" + id + "_" + secret;
  return out;
}

storage::TokenRow Authenticator::revoke(const std::string& id) {
  auto row = store_.revoke_token(id);
  std::lock_guard lock(mutex_);
  known_.erase(id);
  ++revocations_;
  return row;
}

}  // namespace mimic::server
