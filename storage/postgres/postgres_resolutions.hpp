#pragma once
// What unpinned and aliased trajectory requests resolve to (library, skill, version or alias ->
// number and digest), kept in memory so that a trajectory read costs no round trip to the
// database; every instance on the database drops its answers when any of them changes what
// resolves to what. Changes are announced by the database itself: triggers on versions, aliases
// and skills NOTIFY mimic_resolution (migration 3), and a connection of this class LISTENs. While
// that connection is down, nothing is kept (a missed notification cannot leave a stale answer).
// docs/postgresql.md#trajectory-reads says why and what a client may see.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>

#include "storage/sql/sql_store.hpp"

namespace mimic::storage {

class PgResolutions final : public ResolutionCache {
 public:
  // Starts listening on a connection of its own (in the background: a database that is down now
  // only means nothing is kept until it answers).
  explicit PgResolutions(std::string url);
  ~PgResolutions() override;
  PgResolutions(const PgResolutions&) = delete;
  PgResolutions& operator=(const PgResolutions&) = delete;

  Lookup find(const std::string& key) override;
  void remember(std::uint64_t generation, const std::string& key, const SkillStore::ResolvedVersion& v) override;
  // After this instance changed what resolves to what (its own notification comes later).
  void forget_all() override;
  // True while the listening connection is up (answers are being kept).
  bool listening();

 private:
  void listen();
  void set_listening(bool on);

  static constexpr std::size_t kCapacity = 4096;  // entries; all dropped when full
  const std::string url_;
  std::mutex mutex_;
  std::unordered_map<std::string, SkillStore::ResolvedVersion> answers_;
  std::uint64_t generation_ = 0;
  bool listening_ = false;
  std::atomic<bool> stopping_{false};
  std::thread listener_;
};

}  // namespace mimic::storage
