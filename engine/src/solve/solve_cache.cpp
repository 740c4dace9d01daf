#include "iastudio/solve_cache.h"

#include <algorithm>

namespace iastudio {

std::optional<std::vector<long>> SolveCache::find(const std::string& key) const {
  const std::lock_guard lock(mutex_);
  auto it = answers_.find(key);
  if (it == answers_.end()) return std::nullopt;
  return it->second;
}

void SolveCache::store(const std::string& key, std::vector<long> x) {
  const std::lock_guard lock(mutex_);
  if (answers_.count(key)) return;
  if (answers_.size() >= kCapacity) {
    const size_t drop = kCapacity / 4;
    for (size_t i = 0; i < drop; ++i) answers_.erase(order_[i]);
    order_.erase(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  answers_.emplace(key, std::move(x));
  order_.push_back(key);
}

size_t SolveCache::size() const {
  const std::lock_guard lock(mutex_);
  return answers_.size();
}

}  // namespace iastudio
