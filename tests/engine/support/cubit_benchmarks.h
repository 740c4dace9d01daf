#pragma once
// Cubit's interval-assignment problems and IIA's own solutions to them (bench/problems, in the
// repository), for the suites that compare with the anchor.

#include <filesystem>
#include <string>
#include <vector>

namespace iastudio::test {

/// bench/problems/cubit/NAME.json.gz
[[nodiscard]] std::string cubitProblem(const std::string& name);
/// IIA's solution vector of a problem (bench/problems/iia-solutions/NAME.json.gz).
[[nodiscard]] std::vector<long> iiaSolution(const std::string& name);

}  // namespace iastudio::test
