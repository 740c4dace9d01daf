#pragma once
// Private: row numbers by a 64-bit key (presolve's duplicate rows, keyed by a hash of their
// terms), open addressing in two flat arrays. A hash map's node a key was as many allocations
// as the rows themselves, each to free again at the end (155,000 on the largest assemblies).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace iastudio {

class RowsByKey {
 public:
  explicit RowsByKey(size_t expected) { resize(std::max<size_t>(16, 2 * expected)); }
  /// The row under `key`, made `row` (>= 0) where there was none (then `inserted`). The
  /// reference may be assigned (another row takes the key) until the next find().
  int& find(uint64_t key, int row, bool& inserted) {
    if (2 * (used_ + 1) > keys_.size()) resize(2 * keys_.size());
    size_t i = slot(key);
    inserted = rows_[i] < 0;
    if (inserted) keys_[i] = key, rows_[i] = row, ++used_;
    return rows_[i];
  }

 private:
  /// Fibonacci hashing: the product's top bits, so keys alike in their low bits spread too.
  size_t slot(uint64_t key) const {
    const size_t mask = keys_.size() - 1;
    size_t i = static_cast<size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
    while (rows_[i] >= 0 && keys_[i] != key) i = (i + 1) & mask;
    return i;
  }
  void resize(size_t atLeast) {
    size_t size = 16;
    shift_ = 60;
    while (size < atLeast) size *= 2, --shift_;
    std::vector<uint64_t> keys = std::move(keys_);
    std::vector<int> rows = std::move(rows_);
    keys_.assign(size, 0), rows_.assign(size, -1);
    for (size_t i = 0; i < rows.size(); ++i)
      if (rows[i] >= 0) {
        const size_t j = slot(keys[i]);
        keys_[j] = keys[i], rows_[j] = rows[i];
      }
  }
  std::vector<uint64_t> keys_;
  std::vector<int> rows_;  // -1: an empty slot
  size_t used_ = 0;
  int shift_ = 60;  // 64 - log2 of the slots
};

}  // namespace iastudio
