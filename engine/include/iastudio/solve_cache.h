#pragma once
// Incremental re-solve: the optimal answers of independent components, kept between solves.
// After an edit (a goal, bound, firmness or row of one part of the model) only the components
// whose data changed are solved again; the others are taken from here. Only proved optima are
// kept, so a reused answer is exactly what a fresh solve would prove.

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace iastudio {

class SolveCache {
 public:
  /// `key` encodes a component completely (its variables' bounds and goals, its rows).
  [[nodiscard]] std::optional<std::vector<long>> find(const std::string& key) const;
  void store(const std::string& key, std::vector<long> x);
  [[nodiscard]] size_t size() const;

  /// Beyond this many components the oldest answers are dropped (a long session stays small).
  static constexpr size_t kCapacity = 4096;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<long>> answers_;
  std::vector<std::string> order_;  ///< insertion order, for dropping the oldest
};

}  // namespace iastudio
