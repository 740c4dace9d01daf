#include "support/cubit_benchmarks.h"

#include "iastudio/problem_json.h"

namespace iastudio::test {

namespace {
const std::filesystem::path kProblems = IASTUDIO_BENCH_PROBLEMS_DIR;
}

std::string cubitProblem(const std::string& name) {
  return (kProblems / "cubit" / (name + ".json.gz")).string();
}

std::vector<long> iiaSolution(const std::string& name) {
  return readSolutionFile((kProblems / "iia-solutions" / (name + ".json.gz")).string());
}

}  // namespace iastudio::test
