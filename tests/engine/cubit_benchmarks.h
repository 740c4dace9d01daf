#pragma once
// Cubit's interval-assignment problems (shared/benchmarks, beside the repository) and IIA's own
// solutions to them, for the suites that compare with the anchor.

#include <filesystem>
#include <string>
#include <vector>

namespace iastudio::test {

extern const std::filesystem::path kBenchmarks;

/// IIA's solution vector of a problem (iia-solutions/NAME.json.gz).
[[nodiscard]] std::vector<long> iiaSolution(const std::string& name);

}  // namespace iastudio::test

// CI lays shared/ beside the clone; a checkout without it cannot run these.
#define REQUIRE_BENCHMARKS()                                                 \
  if (!std::filesystem::is_directory(iastudio::test::kBenchmarks / "cubit")) \
  GTEST_SKIP() << iastudio::test::kBenchmarks                                \
               << " is missing (shared/benchmarks lies beside the repository)"
