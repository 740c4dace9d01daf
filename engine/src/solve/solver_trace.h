#pragma once
// Private: how much the solver tells on stderr, from IASTUDIO_SOLVER_TRACE (read once): unset
// or 0 nothing; 1 each step of the whole solve (solver.cpp: cut, presolve, parts, assemble,
// teardown) and of each component (component_solver.cpp) with its time; 2 also each
// box the level search decides (level_search.cpp); 3 also each strong-branching search
// (strong_branching.cpp). Anything else counts as 1.

#include <cstdlib>

namespace iastudio {

[[nodiscard]] inline int solverTraceLevel() {
  static const int level = [] {
    const char* text = std::getenv("IASTUDIO_SOLVER_TRACE");
    if (!text) return 0;
    const int n = std::atoi(text);
    return n == 0 && text[0] != '0' ? 1 : n;
  }();
  return level;
}

}  // namespace iastudio
