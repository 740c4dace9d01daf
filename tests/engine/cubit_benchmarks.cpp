#include "cubit_benchmarks.h"

#include "iastudio/problem.h"

namespace iastudio::test {

const std::filesystem::path kBenchmarks = IASTUDIO_BENCHMARKS_DIR;

std::vector<long> iiaSolution(const std::string& name) {
  return readSolutionFile((kBenchmarks / "iia-solutions" / (name + ".json.gz")).string());
}

}  // namespace iastudio::test
