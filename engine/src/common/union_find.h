#pragma once
// Private: disjoint sets over dense indices 0..n-1 (path halving, union by size). Used wherever
// the engine groups things by shared members: surfaces by shared curves (super-vertices, linking
// sets), curves by shared vertices (sub-vertices), variables by shared rows (solver components).

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace iastudio {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), size_t{0});
  }

  /// The representative of x's set.
  [[nodiscard]] size_t find(size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  /// Merges the sets of a and b; false when they were one set already.
  bool join(size_t a, size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }

  [[nodiscard]] size_t size() const { return parent_.size(); }

 private:
  std::vector<size_t> parent_;
  std::vector<size_t> size_;
};

}  // namespace iastudio
