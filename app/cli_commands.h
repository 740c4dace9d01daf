#pragma once
// The subcommands of iastudio-cli, declared once on a CLI11 app and run from parsed options.

#include <optional>
#include <string>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/model_solve.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"
#include "settings_options.h"

namespace CLI {
class App;
}

namespace iastudio::cli {

/// "--row N" (a row id) or "--row KIND" (the first row of that kind).
/// @throws InputError naming the spec when there is no such row.
[[nodiscard]] const ConstraintRow& rowNamed(const ConstraintSystem& system,
                                            const std::string& spec);

/// Replaces this process by the program `name` in this program's folder with the same
/// arguments (a renderer). Returns only by throwing Error ("cannot run ... for `purpose`").
[[noreturn]] void runSibling(const std::string& name, int argc, char** argv,
                             const std::string& purpose);

class Commands {
 public:
  /// argv is kept to hand a render to the sibling renderer when this binary lacks the backend.
  Commands(CLI::App& app, int argc, char** argv);
  /// Runs the parsed subcommand; returns the exit code. Engine errors propagate as exceptions.
  int run();

 private:
  int runExamples();
  int runInfo();
  int runExportStep();
  /// In iastudio-cli: hands over to a renderer (cli_render_handoff.cpp); in the renderers: draws
  /// (cli_render.cpp).
  int runRender();
  int runConstraints();
  int runSolveProblem();
  int runSolve();
  int runExport();
  int runCheckMesh();
  int runMerge();
  /// MODEL, imprinted and merged with --merge.
  Model modelArgument() const;

  CLI::App& app_;
  int argc_;
  char** argv_;
  CLI::App* examples_ = nullptr;
  CLI::App* info_ = nullptr;
  CLI::App* exportStep_ = nullptr;
  CLI::App* render_ = nullptr;
  CLI::App* constraints_ = nullptr;
  CLI::App* solveProblem_ = nullptr;
  CLI::App* solve_ = nullptr;
  CLI::App* export_ = nullptr;
  CLI::App* checkMesh_ = nullptr;
  CLI::App* merge_ = nullptr;
  bool mergeFlag_ = false;
  std::string gmsh_ = "gmsh";
  double gmshTimeLimit_ = 300;
  std::string format_ = "json";
  double timeLimit_ = 60;
  double importTimeout_ = 300;  ///< kDefaultImportTimeout
  SettingsOptions settings_;

  std::string model_;
  std::string project_;
  /// The model and the settings base: from --project when given, else MODEL and none.
  std::pair<Model, Settings> modelAndBase() const;
  struct Solved {
    Model model;
    ConstraintSystem system;
    ModelSolution solution;
  };
  /// The model, its system and a solution with intervals (export, check-mesh); nullopt once the
  /// reason there is none (an inconsistent system, no solution: "...; `nothing`") is printed.
  std::optional<Solved> solvedWithIntervals(const std::string& nothing) const;
  bool json_ = false;
  std::string output_;
  std::string problemOutput_;  ///< constraints --problem
  std::string report_;         ///< solve --report: the HTML page to write
  std::string size_ = "480x360";
  std::string view_ = "iso";
  std::string backend_ = "osmesa";
  std::string reference_;
  double threshold_ = 0.15;
  std::string highlight_;
  std::string emphasizeRow_;  ///< "N" (a row id) or "KIND" (its first row, e.g. sweep-order)
  bool solve_flag_ = false;
  bool colorByRatio_ = false;        ///< render --color-by-f
  std::string surfaces_ = "shaded";  ///< render --surfaces
  std::vector<int> hiddenVolumes_;
};

}  // namespace iastudio::cli
