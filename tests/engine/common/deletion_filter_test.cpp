// The deletion filter keeps an irreducible infeasible subset (common/deletion_filter.h).

#include "common/deletion_filter.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace iastudio;

namespace {
// "Infeasible" when the subset holds both 2 and 5, or both 7 and 8 and 9.
bool conflicting(const std::vector<int>& s) {
  auto has = [&](int v) { return std::count(s.begin(), s.end(), v) > 0; };
  return (has(2) && has(5)) || (has(7) && has(8) && has(9));
}
}  // namespace

TEST(DeletionFilter, KeepsOnlyWhatTheConflictNeeds) {
  const std::vector<int> all = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<int> kept = deletionFilter<int>(all, conflicting);
  // Members are dropped last first, so the later conflict (7, 8, 9) goes and 2, 5 stay.
  EXPECT_EQ(kept, (std::vector<int>{2, 5}));
  EXPECT_TRUE(conflicting(kept));
}

TEST(DeletionFilter, AnOracleThatCannotDecideKeepsTheMember) {
  const std::vector<int> all = {2, 5, 6};
  const std::vector<int> kept =
      deletionFilter<int>(all, [](const std::vector<int>&) { return false; });
  EXPECT_EQ(kept, all);
}

TEST(DeletionFilter, StoppingEarlyKeepsTheUntestedMembers) {
  const std::vector<int> all = {1, 2, 3, 4, 5, 6};
  int tests = 0;
  const std::vector<int> kept = deletionFilter<int>(all, conflicting, [&] { return tests++ < 2; });
  // Only 6 and 5 were tested: 6 dropped, 5 kept; 1..4 untested and kept.
  EXPECT_EQ(kept, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(conflicting(kept));
}
