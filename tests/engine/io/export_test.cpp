// The Cubit journal and the solve --json document (export.h); the Gmsh export has its own suite
// that runs gmsh (gmsh_export_test.cpp).

#include "iastudio/export.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"

using namespace iastudio;
using nlohmann::json;

namespace {

struct Solved {
  Model model;
  ConstraintSystem system;
  ModelSolution solution;
};

Solved solvedCamShaft() {
  Solved s{buildExample("cam-shaft"), {}, {}};
  Settings settings;
  settings.sweeps[1].volume = 1;
  settings.sweeps[1].direction = Vec3{0, 0, -1};
  settings.curves[1].intervals = 12;
  settings.curves[1].firmness = Firmness::Hard;
  s.system = buildConstraintSystem(s.model, settings);
  s.solution = solveModel(s.model, s.system);
  return s;
}

}  // namespace

TEST(Export, TheCubitJournalSetsEveryCurveSchemeAndSweep) {
  const Solved s = solvedCamShaft();
  ASSERT_FALSE(s.solution.result.x.empty());
  const std::string j = cubitJournal(s.model, s.system, s.solution.result.x, "/tmp/cam.step");
  EXPECT_NE(j.find("import step \"/tmp/cam.step\" heal\n"), std::string::npos);
  for (const Curve& c : s.model.curves())
    EXPECT_NE(j.find("curve " + std::to_string(c.id) + " interval " +
                     std::to_string(intervalOf(s.solution.result.x, c.id)) + "\n"),
              std::string::npos);
  EXPECT_NE(j.find("curve 1 interval 12\n"), std::string::npos);
  EXPECT_NE(j.find("curve 1 interval hard\n"), std::string::npos);
  for (const SurfaceAnalysis& a : s.system.surfaces)
    EXPECT_NE(j.find("surface " + std::to_string(a.surface) + " scheme " + schemeName(a.scheme)),
              std::string::npos);
  EXPECT_NE(j.find("volume 1 scheme sweep source surface"), std::string::npos);
}

TEST(Export, TheSolutionDocumentSaysWhichRowsHold) {
  const Solved s = solvedCamShaft();
  const json doc = json::parse(solutionJson(s.model, s.system, s.solution));
  EXPECT_EQ(doc["status"], solveStatusName(s.solution.result.status));
  ASSERT_EQ(doc["curves"].size(), s.model.curves().size());
  EXPECT_EQ(doc["curves"][0]["intervals"], 12);
  ASSERT_EQ(doc["constraints"].size(), s.system.rows.size());
  for (const json& row : doc["constraints"]) EXPECT_EQ(row["satisfied"], true) << row["text"];
  EXPECT_FALSE(doc["linking_sets"].empty());
}

TEST(Export, AnUnknownFormatOrNoSolutionIsRefusedAndNothingIsWritten) {
  const Solved s = solvedCamShaft();
  const std::string out = (std::filesystem::temp_directory_path() / "ia-export-test.x").string();
  std::filesystem::remove(out);
  EXPECT_THROW(exportIntervals(s.model, s.system, s.solution, "vtk", out), InputError);
  ModelSolution none;
  none.result.status = SolveStatus::Infeasible;
  EXPECT_THROW(exportIntervals(s.model, s.system, none, "json", out), InputError);
  EXPECT_FALSE(std::filesystem::exists(out));
  exportIntervals(s.model, s.system, s.solution, "json", out);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(json::parse(text.str())["curves"].size(), s.model.curves().size());
  std::filesystem::remove(out);
}

// A gzipped STEP (or a BREP) is no file gmsh or Cubit can read: the export writes the model as
// STEP beside its output and points there (gmsh used to parse the .gz as a script and never end).
TEST(Export, AGzippedStepModelIsExportedOverACopyEachMesherReads) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ia-export-gz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path gz = dir / "cam.step.gz";
  writeStep(buildExample("cam-shaft"), (dir / "cam.step").string());
  ASSERT_EQ(std::system(("gzip -f '" + (dir / "cam.step").string() + "'").c_str()), 0);
  const Model m = importModel(gz.string());
  Settings settings;
  settings.sweeps[1].direction = Vec3{0, 0, -1};
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  const ModelSolution solution = solveModel(m, system);
  // Gmsh reads a BREP of our own shape, Cubit a plain STEP.
  for (const auto& [format, ext] : {std::pair{"gmsh", ".brep"}, std::pair{"cubit", ".step"}}) {
    const std::string out = (dir / (std::string("cam.") + format)).string();
    exportIntervals(m, system, solution, format, out);
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    // The header comment names the source; what the mesher reads is the copy.
    EXPECT_EQ(text.str().find(gz.string() + "\""), std::string::npos) << format;
    EXPECT_NE(text.str().find("\"" + out + ext + "\""), std::string::npos) << format;
    ASSERT_TRUE(std::filesystem::exists(out + ext)) << format;
    EXPECT_EQ(importModel(out + ext).curves().size(), m.curves().size()) << format;
  }
  std::filesystem::remove_all(dir);
}
