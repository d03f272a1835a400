#pragma once
// Compiled skills (SkillModel) of immutable versions, kept so that trajectory requests do not
// parse and compile a skill each time. Least recently used entries go first.
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "learn/dmp/skill_model.hpp"

namespace mimic::server {

class SkillModelCache {
 public:
  explicit SkillModelCache(std::size_t capacity = 256) : capacity_(capacity) {}
  // The model for `key` (its version digest), built by `make` on a miss.
  template <class Make>
  std::shared_ptr<const SkillModel> get(const std::string& key, Make&& make) {
    {
      std::lock_guard lock(mutex_);
      if (auto it = index_.find(key); it != index_.end()) {
        order_.splice(order_.begin(), order_, it->second);
        return it->second->second;
      }
    }
    auto model = std::make_shared<const SkillModel>(make());  // outside the lock: compiling takes ~0.5 ms
    std::lock_guard lock(mutex_);
    if (auto it = index_.find(key); it != index_.end()) return it->second->second;
    order_.emplace_front(key, model);
    index_[key] = order_.begin();
    if (order_.size() > capacity_) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
    return model;
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const SkillModel>>> order_;
  std::unordered_map<std::string, decltype(order_)::iterator> index_;
};

}  // namespace mimic::server
