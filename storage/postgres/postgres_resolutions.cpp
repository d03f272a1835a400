#include "storage/postgres/postgres_resolutions.hpp"

#include <chrono>
#include <memory>

#include "storage/postgres/postgres.hpp"

namespace mimic::storage {

PgResolutions::PgResolutions(std::string url) : url_(std::move(url)) {
  listener_ = std::thread([this] { listen(); });
}

PgResolutions::~PgResolutions() {
  stopping_ = true;
  listener_.join();  // its waits are bounded: 250 ms, a connect 5 s
}

ResolutionCache::Lookup PgResolutions::find(const std::string& key) {
  std::lock_guard lock(mutex_);
  const auto it = listening_ ? answers_.find(key) : answers_.end();
  if (it != answers_.end()) return {it->second, generation_};
  return {std::nullopt, generation_};
}

void PgResolutions::remember(std::uint64_t generation, const std::string& key, const SkillStore::ResolvedVersion& v) {
  std::lock_guard lock(mutex_);
  // A change since the caller's find() (a notification, a write here) may postdate its read.
  if (!listening_ || generation != generation_) return;
  if (answers_.size() >= kCapacity) answers_.clear();
  answers_.emplace(key, v);
}

void PgResolutions::forget_all() {
  std::lock_guard lock(mutex_);
  answers_.clear();
  ++generation_;
}

bool PgResolutions::listening() {
  std::lock_guard lock(mutex_);
  return listening_;
}

void PgResolutions::set_listening(bool on) {
  std::lock_guard lock(mutex_);
  listening_ = on;
  answers_.clear();
  ++generation_;
}

// (Re)connects once a second while down; once LISTEN runs, answers are kept, and every
// notification drops them all (changes are rare beside reads: no finer bookkeeping).
void PgResolutions::listen() {
  std::unique_ptr<PgConnection> c;
  auto last_try = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  while (!stopping_) {
    try {
      if (!c) {
        if (std::chrono::steady_clock::now() - last_try < std::chrono::seconds(1)) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          continue;
        }
        last_try = std::chrono::steady_clock::now();
        // It only ever waits, so a connection dropped without a word (a NAT, a firewall) would
        // go unnoticed: TCP keepalives find it within ~10 s, and a connect gives up in 5 s.
        c = std::make_unique<PgConnection>(url_, std::initializer_list<std::pair<const char*, const char*>>{
                                                     {"connect_timeout", "5"}, {"keepalives", "1"}, {"keepalives_idle", "4"},
                                                     {"keepalives_interval", "2"}, {"keepalives_count", "3"}});
        c->exec("LISTEN mimic_resolution");
        set_listening(true);  // from here on no change goes unheard
      }
      if (c->wait_for_notifications(250) > 0) forget_all();
    } catch (const std::exception&) {
      c.reset();
      set_listening(false);
    }
  }
}

}  // namespace mimic::storage
