#pragma once
// What planning decided for the trajectory requests served lately (plan::PlanOutcome: the time
// scale, the feasibility, the arm's start; or the refusal), by version digest and request, so a
// request asked again costs one rollout and no limit check: planning is deterministic, so the
// trajectory is the same bytes. Least recently used first out; ~1 KB an entry.
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "plan/limited_rollout.hpp"

namespace mimic::server {

class PlanMemo {
 public:
  explicit PlanMemo(std::size_t capacity = 8192) : capacity_(capacity) {}
  std::optional<plan::PlanOutcome> find(const std::string& key) {
    std::lock_guard lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->second;
  }
  void keep(const std::string& key, plan::PlanOutcome outcome) {
    if (capacity_ == 0) return;
    std::lock_guard lock(mutex_);
    if (index_.count(key)) return;
    order_.emplace_front(key, std::move(outcome));
    index_[key] = order_.begin();
    if (order_.size() > capacity_) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::list<std::pair<std::string, plan::PlanOutcome>> order_;
  std::unordered_map<std::string, decltype(order_)::iterator> index_;
};

}  // namespace mimic::server
