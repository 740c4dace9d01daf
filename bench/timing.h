#pragma once
// What every benchmark program here reports: medians of wall-clock seconds.

#include <algorithm>
#include <chrono>
#include <vector>

namespace iastudio::bench {

/// The median (the mean of the middle two for an even count); 0 for none.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0;
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

/// Wall-clock seconds of one call of f.
template <typename F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace iastudio::bench
