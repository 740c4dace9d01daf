#pragma once
// The engine's one index convention: entities have 1-based ids per kind, and a table with one
// entry per entity stores entity id N at position N - 1. ById<T> is such a table; it is indexed
// by the id itself, so no caller writes "id - 1". Plain vectors of intervals use the same layout
// (curve N at position N - 1): see intervalOf.

#include <cstddef>
#include <vector>

#include "iastudio/error.h"
#include "iastudio/topology.h"

namespace iastudio {

template <class T>
class ById {
 public:
  ById() = default;
  explicit ById(std::vector<T> byPosition) : items_(std::move(byPosition)) {}
  ById(size_t count, const T& value) : items_(count, value) {}

  /// The entry of entity `id` (1-based). @throws Error when there is none.
  [[nodiscard]] const T& operator[](Id id) const { return items_.at(position(id)); }
  [[nodiscard]] T& operator[](Id id) { return items_.at(position(id)); }

  [[nodiscard]] size_t size() const { return items_.size(); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  void push_back(T value) { items_.push_back(std::move(value)); }
  [[nodiscard]] auto begin() const { return items_.begin(); }
  [[nodiscard]] auto end() const { return items_.end(); }
  [[nodiscard]] auto begin() { return items_.begin(); }
  [[nodiscard]] auto end() { return items_.end(); }
  /// The entries in id order (entity N at position N - 1).
  [[nodiscard]] const std::vector<T>& byPosition() const { return items_; }

 private:
  static size_t position(Id id) {
    if (id < 1) throw Error("id " + std::to_string(id) + " is not an entity id (ids start at 1)");
    return static_cast<size_t>(id - 1);
  }
  std::vector<T> items_;
};

/// Curve `curve`'s entry in a vector of intervals laid out by curve id (curve N at N - 1).
[[nodiscard]] inline long intervalOf(const std::vector<long>& intervals, Id curve) {
  return intervals.at(static_cast<size_t>(curve - 1));
}

}  // namespace iastudio
