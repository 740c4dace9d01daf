// ia-problem/1 files: reading with validation, the independent check of a solution and the ratio
// vector. IIA's own numbers for its solutions (bench/problems/iia-solutions, measured by IIA's
// driver) serve as the reference for the check and the ratios.

#include <gtest/gtest.h>

#include <map>

#include "iastudio/error.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "support/cubit_benchmarks.h"

using namespace iastudio;
using iastudio::test::cubitProblem;
using iastudio::test::iiaSolution;

namespace {

std::string readFailure(const std::string& text) {
  try {
    (void)parseProblemJson(text, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Problem, CubitFilesReadWithTheAnchorsSizes) {
  const std::map<std::string, std::pair<size_t, size_t>> sizes = {
      {"1583197819390", {4, 4}},
      {"1583197986982", {183, 59}},
      {"1583198028742", {30, 6}},
      {"scale_fin_pave1_AA", {1690, 424}},
      {"scale_fin_pave1_EE", {26890, 6724}},
      {"scale_fin_pave4_DD", {13450, 3364}}};
  for (const auto& [name, size] : sizes) {
    const Problem p = readProblemFile(cubitProblem(name));
    EXPECT_EQ(p.variables.size(), size.first) << name;
    EXPECT_EQ(p.rows.size(), size.second) << name;
    // Written and read back: the same problem.
    EXPECT_EQ(problemToJson(parseProblemJson(problemToJson(p), "again")), problemToJson(p)) << name;
  }
}

TEST(Problem, TheCheckAndTheRatiosAgreeWithTheAnchor) {
  struct Expected {
    std::string name;
    size_t rows, bounds;
    double maxF, sumF;
  };
  // IIA's driver's report: violations, max f and sum f of IIA's own solutions.
  for (const Expected& e :
       {Expected{"1583197819390", 4, 0, 0, 0}, Expected{"1583198028742", 6, 0, 1.02246, 26.4122},
        Expected{"scale_fin_pave1_AA", 0, 0, 1, 1266},
        Expected{"scale_fin_pave4_AA", 0, 0, 4, 3319.59},
        Expected{"1583197986982", 0, 0, 47025.9, 97587.8}}) {
    SCOPED_TRACE(e.name);
    const Problem p = readProblemFile(cubitProblem(e.name));
    const std::vector<long> x = iiaSolution(e.name);
    const Violations v = checkSolution(p, x);
    EXPECT_EQ(v.rows.size(), e.rows);
    EXPECT_EQ(v.variables.size(), e.bounds);
    const std::vector<double> f = ratioVector(p, x);
    if (e.maxF == 0) {
      EXPECT_TRUE(f.empty());  // no goals
      continue;
    }
    EXPECT_NEAR(f.front(), e.maxF, 1e-5 * e.maxF);
    double sum = 0;
    for (double value : f) sum += value;
    EXPECT_NEAR(sum, e.sumF, 1e-5 * e.sumF);
  }
}

TEST(Problem, EvenRowsMeanEvenAndAtLeastFourAboveTheRhs) {
  const Problem p =
      parseProblemJson(R"({"format": "ia-problem/1", "variables": [{"lo": 1, "hi": null, "goal": 2},
      {"lo": 1, "hi": null, "goal": null}], "constraints": [{"sense": "even", "terms": [[0, 1], [1, 1]], "rhs": 1}]})",
                       "p");
  EXPECT_TRUE(checkSolution(p, {2, 3}).none());   // 5 - 1 = 4
  EXPECT_FALSE(checkSolution(p, {2, 2}).none());  // 3: odd
  EXPECT_FALSE(checkSolution(p, {1, 2}).none());  // 3 - 1 = 2 < 4
  EXPECT_EQ(checkSolution(p, {0, 5}).variables, std::vector<int>{0});
  EXPECT_EQ(ratioVector(p, {1, 9}), std::vector<double>{2.0});  // g/x below the goal
  EXPECT_EQ(ratioVector(p, {6, 9}), std::vector<double>{3.0});  // x/g above it
}

TEST(Problem, MalformedFilesAreRefusedNamingTheField) {
  EXPECT_NE(readFailure("{").find("p.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(readFailure(R"({"format": "ia-problem/2"})"),
            "p.json: format: expected \"ia-problem/1\", got \"ia-problem/2\"");
  const std::string head =
      R"({"format": "ia-problem/1", "variables": [{"lo": 1, "hi": null, "goal": 2}, )";
  EXPECT_EQ(readFailure(head + R"({"lo": 5, "hi": 3, "goal": 1}], "constraints": []})"),
            "p.json: variables[1]: lower bound 5 exceeds upper bound 3");
  EXPECT_EQ(readFailure(head + R"({"lo": 1, "hi": null, "goal": -2}], "constraints": []})"),
            "p.json: variables[1].goal: must be a positive number, got -2");
  EXPECT_EQ(readFailure(head + R"({"lo": 1, "hi": null, "goal": "nan"}], "constraints": []})"),
            "p.json: variables[1].goal: expected a number or null, got \"nan\"");
  EXPECT_EQ(readFailure(head + R"({"lo": 1.5, "hi": null, "goal": 1}], "constraints": []})"),
            "p.json: variables[1].lo: expected an integer or null, got 1.5");
  const std::string vars = head + R"({"lo": 1, "hi": null, "goal": 1}], )";
  EXPECT_EQ(readFailure(
                vars + R"("constraints": [{"sense": "=", "terms": [[0, 1], [2, -1]], "rhs": 0}]})"),
            "p.json: constraints[0].terms[1]: column 2 out of range (2 variables)");
  EXPECT_EQ(readFailure(
                vars + R"("constraints": [{"sense": "=", "terms": [[1, 1], [1, -1]], "rhs": 0}]})"),
            "p.json: constraints[0].terms[1]: column 1 appears twice in the row");
  EXPECT_EQ(readFailure(vars + R"("constraints": [{"sense": "<", "terms": [], "rhs": 0}]})"),
            "p.json: constraints[0].sense: expected \"=\", \"<=\", \">=\" or \"even\"");
  EXPECT_EQ(
      readFailure(vars + R"("constraints": [{"sense": "=", "terms": [[0, 1]], "rhs": 0.5}]})"),
      "p.json: constraints[0].rhs: expected an integer, got 0.5");
  EXPECT_THROW((void)readProblemFile("/nonexistent/p.json"), InputError);
}

TEST(Problem, TermsInAnyOrderAreReadWithTheirColumnsAscending) {
  // The format asks for distinct columns, not sorted ones: a hand-written or generated file may
  // list them in any order; the rows keep theirs ascending (what the solver's rows rely on).
  const Problem p = parseProblemJson(
      R"({"format": "ia-problem/1", "variables": [{"lo": 1, "goal": 2}, {"lo": 1, "goal": 3},
          {"lo": 1, "goal": 4}],
          "constraints": [{"sense": "=", "terms": [[2, 1], [0, -1], [1, 2]], "rhs": 3}]})",
      "p.json");
  ASSERT_EQ(p.rows.size(), 1u);
  const std::vector<std::pair<int, long>> ascending = {{0, -1}, {1, 2}, {2, 1}};
  EXPECT_EQ(p.rows[0].terms, ascending);
}

TEST(Problem, NamesSurviveAWriteAndReadAndDefaultsStayImplicit) {
  Problem p;
  ProblemVariable a, b;
  a.lo = 1, a.goal = 2.5, a.name = "curve 12";
  b.lo = 2, b.hi = 9, b.name = "x1";
  p.variables = {a, b};
  ProblemRow r;
  r.terms = {{0, 1}, {1, -1}}, r.sense = Sense::Equal, r.name = "surface 4 (map, i)";
  p.rows = {r};
  const std::string text = problemToJson(p);
  EXPECT_EQ(text.find("\"x1\""), std::string::npos);  // the default is not written
  const Problem back = parseProblemJson(text, "memory");
  ASSERT_EQ(back.variables.size(), 2U);
  EXPECT_EQ(back.variables[0].name, "curve 12");
  EXPECT_EQ(back.variables[1].name, "x1");
  EXPECT_EQ(back.variables[1].hi, 9);
  ASSERT_EQ(back.rows.size(), 1U);
  EXPECT_EQ(back.rows[0].name, "surface 4 (map, i)");
  EXPECT_EQ(back.rows[0].terms, r.terms);
}

TEST(Problem, HostileNumbersAndNestingAreClearInputErrors) {
  // A number beyond double's range: nlohmann reports an overflow, which is the user's input.
  EXPECT_NE(readFailure(R"({"format": "ia-problem/1", "variables": [{"goal": 1e999}]})")
                .find("p.json: not valid JSON (["),
            std::string::npos);
  // Deep nesting is refused before anything recurses over it.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(readFailure(deep).find("p.json: not valid JSON (nested more than 64 levels deep)"),
            std::string::npos);
  // 64 levels are read (as far as nesting goes: then the document is not a problem), 65 are not,
  // and brackets inside strings do not count.
  const std::string at64 = std::string(64, '[') + std::string(64, ']');
  const std::string at65 = std::string(65, '[') + std::string(65, ']');
  EXPECT_EQ(readFailure(at64).find("nested more than"), std::string::npos) << readFailure(at64);
  EXPECT_NE(readFailure(at65).find("nested more than 64 levels deep"), std::string::npos);
  const std::string quoted =
      R"({"format": "ia-problem/1", "name": "[[[[\"{{{{", "variables": [{"goal": 2}], "constraints": []})";
  EXPECT_EQ(readFailure(quoted), "no error") << "a bracket inside a string counted as nesting";
}

TEST(Problem, DevicesAreRefusedBeforeTheyAreOpened) {
  try {
    (void)readProblemFile("/dev/zero");
    FAIL() << "read /dev/zero";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: not a regular file (the problem file must be a file)");
  }
}
