// libFuzzer harness: any bytes as an ia-problem/1 file. Bad input must be an InputError (any
// other exception, a crash, a hang or a sanitizer report is a finding); a problem that parses is
// solved with a short time limit, and an answer called optimal or feasible must keep every row
// and bound by the independent check.

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "iastudio/error.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/solver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace iastudio;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Problem problem;
  try {
    problem = parseProblemJson(text, "fuzz input");
  } catch (const InputError&) {
    return 0;
  }
  SolveOptions options;
  options.timeLimitSeconds = 0.2;
  options.threads = 1;
  SolveResult result;
  try {
    result = solveProblem(problem, options);
  } catch (const InputError&) {
    return 0;
  }
  if (result.status == SolveStatus::Optimal || result.status == SolveStatus::Feasible) {
    if (!checkSolution(problem, result.x).none()) {
      std::cerr << "a " << solveStatusName(result.status) << " answer breaks a row or bound\n";
      std::abort();
    }
  }
  return 0;
}
