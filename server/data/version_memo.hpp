#pragma once
// What a request builds from a version's stored documents (its distribution, parsed:
// server/routes/served_distribution.cpp), kept so that the next request asking for the same version
// reads and parses nothing. Versions are immutable, so an entry never goes stale while its version
// lives; the key holds the version's digest as the request resolved it, so a skill deleted and
// learned again at the same number (another skill document) is another entry, and forget() drops a
// library's or a skill's entries when this instance deletes it (docs/performance.md#spread-and-via).
// Least recently used entries go first. A build that began before a forget() is returned to its
// caller but not kept: it may have read the version forget() was called for (a request still
// parsing a skill when this instance deletes it would otherwise put the deleted entry back).
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace mimic::server {

template <class T>
class VersionMemo {
 public:
  struct Key {
    std::string library, skill;
    std::int64_t number = 0;
    std::string digest;
  };

  explicit VersionMemo(std::size_t capacity) : capacity_(capacity) {}

  // The value for `key`, built by `make` (returning a T) on a miss; what make throws goes to the
  // caller and nothing is kept. Capacity 0 keeps nothing (every request builds afresh).
  template <class Make>
  std::shared_ptr<const T> get(const Key& key, Make&& make) {
    const std::string id = text_of(key);
    std::uint64_t begun = 0;  // the forgets before this build
    {
      std::lock_guard lock(mutex_);
      if (auto it = index_.find(id); it != index_.end()) {
        order_.splice(order_.begin(), order_, it->second);
        return it->second->value;
      }
      begun = forgets_;
    }
    auto value = std::make_shared<const T>(make());  // outside the lock: parsing takes milliseconds
    if (capacity_ == 0) return value;
    std::lock_guard lock(mutex_);
    if (forgets_ != begun) return value;  // a forget since it began (the class's comment)
    if (auto it = index_.find(id); it != index_.end()) return it->second->value;
    order_.push_front({key.library, key.skill, id, value});
    index_[id] = order_.begin();
    if (order_.size() > capacity_) {
      index_.erase(order_.back().id);
      order_.pop_back();
    }
    return value;
  }

  // After this instance deleted a library (skill: nullopt) or one skill: its entries go.
  void forget(const std::string& library, const std::optional<std::string>& skill) {
    std::lock_guard lock(mutex_);
    ++forgets_;
    for (auto it = order_.begin(); it != order_.end();) {
      if (it->library == library && (!skill || it->skill == *skill)) {
        index_.erase(it->id);
        it = order_.erase(it);
      } else {
        ++it;
      }
    }
  }

  std::size_t size() {
    std::lock_guard lock(mutex_);
    return order_.size();
  }

 private:
  // Names are [A-Za-z0-9._-] (require_name), so '/' cannot occur inside one.
  static std::string text_of(const Key& k) {
    return k.library + '/' + k.skill + '/' + std::to_string(k.number) + '/' + k.digest;
  }
  struct Entry {
    std::string library, skill, id;
    std::shared_ptr<const T> value;
  };
  std::size_t capacity_;
  std::mutex mutex_;
  // Every forget() counts, not only its library's or skill's: builds in flight across a delete
  // (rare) go unkept and are built again, and nothing grows per name deleted.
  std::uint64_t forgets_ = 0;
  std::list<Entry> order_;
  std::unordered_map<std::string, typename std::list<Entry>::iterator> index_;
};

}  // namespace mimic::server
