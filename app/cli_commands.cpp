#include "cli_commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "iastudio/constraint_json.h"
#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/export.h"
#include "iastudio/files.h"
#include "iastudio/gmsh_check.h"
#include "iastudio/html_report.h"
#include "iastudio/merge.h"
#include "iastudio/model_io.h"
#include "iastudio/model_json.h"
#include "iastudio/model_problem.h"
#include "iastudio/model_solve.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/project.h"
#include "iastudio/solve_report.h"
#include "iastudio/solver.h"
#include "iastudio/sweep.h"

namespace iastudio::cli {

namespace {

/// 0 with intervals; 1 without, saying why on stderr: for an infeasible problem the rows and
/// bounds that conflict, otherwise the solver's explanation (the part with no point in time, the
/// number out of range).
int solveExitCode(const SolveResult& r) {
  if (r.status == SolveStatus::Infeasible) {
    std::cerr << "error: infeasible; these rows and bounds have no integer solution together:\n"
              << r.explanation;
    return 1;
  }
  if (!r.x.empty()) return 0;
  std::cerr << "error: ";
  if (r.status != SolveStatus::Error) std::cerr << solveStatusName(r.status) << ": ";
  std::cerr << (r.explanation.empty() ? "no intervals" : r.explanation);
  if (r.explanation.empty() || r.explanation.back() != '\n') std::cerr << "\n";
  return 1;
}

/// Prints the rows that combine into 0 = k, when there are any.
bool reportedInconsistent(const ConstraintSystem& system) {
  if (system.reduction.consistent()) return false;
  std::cerr << "error: the constraints are inconsistent; these rows combine into 0 = "
            << system.reduction.conflictValue << ":\n"
            << system.reduction.conflictText;
  return true;
}

constexpr const char* kMergeHelp =
    "imprint and merge touching volumes first (shared surfaces and curves; see `merge`)";

/// --time-limit: finite, positive seconds, at most a million (NaN, inf and negatives are refused
/// rather than wrapped into a deadline in the past).
const CLI::Validator kSeconds(
    [](std::string& text) -> std::string {
      const std::optional<double> v = wholeReal(text);
      if (!v || !(*v > 0) || *v > 1e6)
        return "expected seconds, more than 0 and at most 1e6, got '" + text + "'";
      return {};
    },
    "SECONDS");

}  // namespace

Commands::Commands(CLI::App& app, int argc, char** argv) : app_(app), argc_(argc), argv_(argv) {
  examples_ = app.add_subcommand("examples", "List the built-in example solids");

  info_ = app.add_subcommand("info", "Print the topology of a model");
  info_->add_option("MODEL", model_, "STEP/BREP file or example:NAME")->required();
  info_->add_flag("--json", json_, "Print JSON");
  info_->add_flag("--merge", mergeFlag_, kMergeHelp);

  merge_ = app.add_subcommand(
      "merge", "Imprint and merge touching volumes; write the merged model (STEP or BREP)");
  merge_->add_option("MODEL", model_, "STEP/BREP file or example:NAME")->required();
  merge_
      ->add_option("--output,-o", output_,
                   "file to write: .brep keeps the shared surfaces; .step/.stp holds the "
                   "volumes apart, imprinted (read it with --merge)")
      ->required();

  exportStep_ = app.add_subcommand("export-step", "Write a model (e.g. an example) as STEP");
  exportStep_->add_option("MODEL", model_, "STEP/BREP file or example:NAME")->required();
  exportStep_->add_option("--output,-o", output_, "STEP file to write")->required();
  exportStep_->add_flag("--merge", mergeFlag_, kMergeHelp);

  constraints_ = app.add_subcommand(
      "constraints", "Print schemes, vertex types, i-j labels, constraint rows and curve goals");
  constraints_->add_option("MODEL", model_, "STEP/BREP file or example:NAME (or --project)");
  constraints_->add_flag("--merge", mergeFlag_, kMergeHelp);
  constraints_->add_option("--project", project_,
                           "a project file (.iaproj): its model and settings");
  constraints_->add_flag("--json", json_, "Print JSON");
  constraints_->add_option("--problem", problemOutput_,
                           "also write the interval problem as an ia-problem/1 file (for "
                           "solve-problem and other solvers)");
  settings_.addTo(*constraints_);

  solveProblem_ = app.add_subcommand("solve-problem", "Solve an ia-problem/1 file");
  solveProblem_->add_option("FILE", model_, "problem file (.json, optionally .gz)")->required();
  solveProblem_->add_flag("--json", json_, "Print JSON");
  solveProblem_->add_option("--time-limit", timeLimit_, "seconds")
      ->capture_default_str()
      ->check(kSeconds);

  solve_ = app.add_subcommand("solve", "Assign intervals to every curve of a model");
  solve_->add_option("MODEL", model_, "STEP/BREP file or example:NAME (or --project)");
  solve_->add_flag("--merge", mergeFlag_, kMergeHelp);
  solve_->add_option("--project", project_, "a project file (.iaproj): its model and settings");
  solve_->add_flag("--json", json_, "Print JSON");
  solve_->add_option("--time-limit", timeLimit_, "seconds")->capture_default_str()->check(kSeconds);
  solve_->add_option("--report", report_,
                     "also write an HTML page: status, histogram of f, the worst curves and what "
                     "limits them, every curve");
  settings_.addTo(*solve_);

  export_ =
      app.add_subcommand("export", "Solve and write the intervals for Cubit, Gmsh or as JSON");
  export_->add_option("MODEL", model_, "STEP/BREP file or example:NAME (or --project)");
  export_->add_flag("--merge", mergeFlag_, kMergeHelp);
  export_->add_option("--project", project_, "a project file (.iaproj): its model and settings");
  export_->add_option("--format", format_, "cubit, gmsh or json")
      ->check(CLI::IsMember({"cubit", "gmsh", "json"}))
      ->capture_default_str();
  export_->add_option("--output,-o", output_, "file to write")->required();
  export_->add_option("--time-limit", timeLimit_, "seconds")
      ->capture_default_str()
      ->check(kSeconds);
  settings_.addTo(*export_);

  checkMesh_ = app.add_subcommand(
      "check-mesh", "Solve, mesh every face with Gmsh from the export and compare (all quads?)");
  checkMesh_->add_option("MODEL", model_, "STEP/BREP file or example:NAME (or --project)");
  checkMesh_->add_flag("--merge", mergeFlag_, kMergeHelp);
  checkMesh_->add_option("--project", project_, "a project file (.iaproj): its model and settings");
  checkMesh_->add_option("--gmsh", gmsh_, "the gmsh executable")->capture_default_str();
  checkMesh_->add_option("--gmsh-time-limit", gmshTimeLimit_, "seconds for gmsh")
      ->capture_default_str()
      ->check(kSeconds);
  checkMesh_->add_option("--time-limit", timeLimit_, "seconds for the solve")
      ->capture_default_str()
      ->check(kSeconds);
  settings_.addTo(*checkMesh_);

  render_ = app.add_subcommand("render", "Render a model to a PNG without a window");
  render_->add_option("MODEL", model_, "STEP/BREP file or example:NAME (or --project)");
  render_->add_flag("--merge", mergeFlag_, kMergeHelp);
  render_->add_option("--project", project_, "a project file (.iaproj): its model and settings");
  render_->add_option("--output,-o", output_, "PNG file to write")->required();
  render_
      ->add_option("--size", size_,
                   "WIDTHxHEIGHT (beyond 960x720, text, lines and points scale with it)")
      ->capture_default_str();
  render_->add_option("--view", view_, "iso, top, front or right")
      ->check(CLI::IsMember({"iso", "top", "front", "right"}))
      ->capture_default_str();
  render_->add_option("--backend", backend_, "osmesa, egl or glx")
      ->check(CLI::IsMember({"osmesa", "egl", "glx"}))
      ->capture_default_str();
  render_->add_option("--reference", reference_, "baseline PNG; exit 0 only when it matches");
  render_->add_option("--threshold", threshold_, "allowed image error")->capture_default_str();
  render_->add_option("--highlight", highlight_,
                      "curve:N or surface:N to draw highlighted (a surface with its vertex types "
                      "and i-j labels)");
  render_->add_option("--row", emphasizeRow_,
                      "constraint row N, or the first row of a kind (sweep-order, map-i, ...): "
                      "draw its curves thick");
  render_->add_flag("--solve", solve_flag_, "solve and draw each curve's intervals");
  render_->add_flag("--color-by-f", colorByRatio_,
                    "with --solve: colour each curve by its ratio f (green at its goal, red from "
                    "f = 2) with a colour bar");
  render_->add_option("--hide-volume", hiddenVolumes_, "a volume not to draw (repeatable)");
  render_
      ->add_option("--surfaces", surfaces_,
                   "shaded, transparent (see hidden holes and paths) or wireframe (curves only)")
      ->check(CLI::IsMember({"shaded", "transparent", "wireframe"}))
      ->capture_default_str();
  settings_.addTo(*render_, "--interval-size");

  for (CLI::App* reader :
       {info_, merge_, exportStep_, constraints_, solve_, export_, checkMesh_, render_})
    reader->add_option("--import-timeout", importTimeout_, "seconds a STEP read may take")
        ->capture_default_str()
        ->check(kSeconds);
}

int Commands::run() {
  setImportTimeout(importTimeout_);
  if (*examples_) return runExamples();
  if (*info_) return runInfo();
  if (*exportStep_) return runExportStep();
  if (*render_) return runRender();
  if (*constraints_) return runConstraints();
  if (*solveProblem_) return runSolveProblem();
  if (*solve_) return runSolve();
  if (*export_) return runExport();
  if (*checkMesh_) return runCheckMesh();
  if (*merge_) return runMerge();
  return 2;
}

int Commands::runExamples() {
  for (const ExampleInfo& e : listExamples()) std::cout << e.name << "\t" << e.description << "\n";
  return 0;
}

Model Commands::modelArgument() const {
  Model model = loadModel(model_);
  return mergeFlag_ ? imprintAndMerge(model).model : model;
}

int Commands::runInfo() {
  const Model model = modelArgument();
  const auto sweeps = intendedSweeps(model);
  // The readiness check of an assembly: touching surfaces a merge would share (none once
  // --merge has merged them all).
  const std::vector<SurfaceContact> contacts =
      mergeFlag_ ? std::vector<SurfaceContact>{} : unmergedContacts(model);
  const SharedEntities shared = sharedEntities(model);
  if (json_) {
    nlohmann::ordered_json out = nlohmann::ordered_json::parse(modelToJson(model, sweeps));
    out["shared"] = {{"surfaces", shared.surfaces}, {"curves", shared.curves}};
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const SurfaceContact& c : contacts)
      list.push_back({{"surface", c.surface},
                      {"volume", c.volume},
                      {"other_surface", c.otherSurface},
                      {"other_volume", c.otherVolume},
                      {"text", contactText(c)}});
    out["unmerged_contacts"] = list;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << modelSummary(model, sweeps);
  if (model.volumes().size() > 1)
    std::cout << "  merged: " << shared.surfaces.size() << " surfaces and " << shared.curves.size()
              << " curves shared between volumes\n";
  for (const SurfaceContact& c : contacts) std::cout << "  not merged: " << contactText(c) << "\n";
  if (!contacts.empty())
    std::cout << "  " << contacts.size()
              << (contacts.size() == 1 ? " touching surface pair is"
                                       : " touching surface pairs are")
              << " not merged: run with --merge (or `merge`) for a conformal mesh\n";
  return 0;
}

int Commands::runMerge() {
  const Model model = loadModel(model_);
  const MergeResult merged = imprintAndMerge(model);
  const SharedEntities shared = sharedEntities(merged.model);
  const std::string ext = lowerExtension(output_);
  if (ext == ".brep" || ext == ".brp")
    writeBrep(merged.model, output_);
  else if (ext == ".step" || ext == ".stp")
    writeStep(merged.model, output_);
  else
    throw InputError(output_ + ": expected a .step, .stp or .brep file to write");
  std::cout << model.source() << ": " << model.volumes().size() << " volumes, "
            << merged.contacts.size()
            << (merged.contacts.size() == 1 ? " touching surface pair" : " touching surface pairs")
            << " merged in " << merged.seconds << " s: " << merged.model.surfaces().size()
            << " surfaces (" << shared.surfaces.size() << " shared), "
            << merged.model.curves().size() << " curves (" << shared.curves.size() << " shared)\n"
            << "wrote " << output_ << "\n";
  if (ext != ".brep" && ext != ".brp")
    std::cout << "note: STEP holds the volumes apart (their faces imprinted): read it with "
                 "--merge to share them again, or write .brep to keep them shared\n";
  return 0;
}

std::pair<Model, Settings> Commands::modelAndBase() const {
  if (!project_.empty() && !model_.empty()) throw InputError("give MODEL or --project, not both");
  if (project_.empty() && model_.empty()) throw InputError("MODEL or --project is required");
  if (model_.empty()) {
    Project project = readProject(project_);
    project.merge = project.merge || mergeFlag_;
    return {loadProjectModel(project), project.settings};
  }
  return {modelArgument(), Settings{}};
}

int Commands::runConstraints() {
  const auto [model, base] = modelAndBase();
  const ConstraintSystem system =
      buildConstraintSystem(model, settings_.resolve(model.volumes().size(), base));
  std::cout << (json_ ? constraintSystemToJson(model, system) + "\n"
                      : constraintSystemSummary(model, system));
  if (reportedInconsistent(system)) return 1;
  if (!problemOutput_.empty()) {
    writeFileAtomically(problemOutput_, problemToJson(problemFromSystem(model, system)) + "\n");
    std::cerr << "wrote " << problemOutput_ << "\n";
  }
  return 0;
}

void runSibling(const std::string& name, int argc, char** argv, const std::string& purpose) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string sibling = (self.parent_path() / name).string();
  std::vector<char*> args(argv, argv + argc);
  args[0] = const_cast<char*>(sibling.c_str());
  args.push_back(nullptr);
  execv(sibling.c_str(), args.data());
  throw Error("cannot run " + sibling + " for " + purpose);
}

const ConstraintRow& rowNamed(const ConstraintSystem& system, const std::string& spec) {
  if (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos) {
    const long id = spec.size() > 9 ? 0 : std::stol(spec);
    if (id < 1 || id > static_cast<long>(system.rows.size()))
      throw InputError("--row " + spec + ": there are " + std::to_string(system.rows.size()) +
                       " constraint rows");
    return system.row(static_cast<int>(id));
  }
  const auto kind = parseRowKind(spec);
  if (!kind) throw InputError("--row " + spec + ": expected a row number or a row kind");
  for (const ConstraintRow& r : system.rows)
    if (r.origin.kind == *kind) return r;
  throw InputError("--row " + spec + ": the model has no row of that kind");
}

namespace {
nlohmann::ordered_json problemSummary(const Problem& problem, const SolveResult& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::parse(solveReportJson(r));
  out["x"] = r.x;
  out["lex_top"] = std::vector<double>(
      r.ratios.begin(), r.ratios.begin() + std::min<long>(10, static_cast<long>(r.ratios.size())));
  double sum = 0;
  for (double f : r.ratios) sum += f;
  out["sum_f"] = sum;
  if (!r.x.empty()) {
    const Violations v = checkSolution(problem, r.x);
    out["violations"] = {{"rows", v.rows.size()}, {"bounds", v.variables.size()}};
  } else {
    out["violations"] = nullptr;
  }
  if (r.status == SolveStatus::Infeasible) {
    out["conflict_rows"] = r.conflictRows;
    out["conflict_variables"] = r.conflictVariables;
  }
  return out;
}
}  // namespace

int Commands::runSolveProblem() {
  const Problem problem = readProblemFile(model_);
  if (problem.variables.empty()) throw InputError(model_ + ": no variables: nothing to solve");
  SolveOptions options;
  options.timeLimitSeconds = timeLimit_;
  const SolveResult r = solveProblem(problem, options);
  const auto summary = problemSummary(problem, r);
  if (json_) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << problem.name << ": " << solveStatusName(r.status) << " in " << r.seconds << " s, "
              << r.components << " components";
    if (!r.ratios.empty())
      std::cout << ", max f " << r.ratios.front() << ", sum f " << summary["sum_f"].get<double>();
    if (!r.x.empty())
      std::cout << ", violations " << summary["violations"]["rows"] << " rows "
                << summary["violations"]["bounds"] << " bounds";
    std::cout << "\n";
  }
  return solveExitCode(r);
}

int Commands::runSolve() {
  const auto [model, base] = modelAndBase();
  const ConstraintSystem system =
      buildConstraintSystem(model, settings_.resolve(model.volumes().size(), base));
  if (reportedInconsistent(system)) return 1;
  const ModelSolution solution = solveModel(model, system, timeLimit_);
  const SolveResult& r = solution.result;
  if (!report_.empty()) {
    PendingFile page(report_);
    writeWhole(page, solveReportHtml(model, system, solution));
    page.commit();
  }
  if (json_) {
    std::cout << solutionJson(model, system, solution);
  } else {
    std::cout << model.source() << ": " << solveStatusName(r.status) << " in " << r.seconds << " s";
    if (!r.ratios.empty()) std::cout << ", max f " << r.ratios.front();
    std::cout << "\n";
    for (const std::string& reason : system.unswept) std::cout << "  unswept: " << reason << "\n";
    for (const Curve& c : model.curves())
      if (!r.x.empty())
        std::cout << "  " << displayName(EntityKind::Curve, c.id) << ": " << intervalOf(r.x, c.id)
                  << " (goal " << system.curves[c.id].goal << ")\n";
  }
  return solveExitCode(r);
}

std::optional<Commands::Solved> Commands::solvedWithIntervals(const std::string& nothing) const {
  auto [model, base] = modelAndBase();
  ConstraintSystem system =
      buildConstraintSystem(model, settings_.resolve(model.volumes().size(), base));
  if (reportedInconsistent(system)) return std::nullopt;
  ModelSolution solution = solveModel(model, system, timeLimit_);
  if (solution.result.x.empty()) {
    std::cerr << "error: " << solveStatusName(solution.result.status) << "; " << nothing << "\n"
              << solution.result.explanation;
    return std::nullopt;
  }
  return Solved{std::move(model), std::move(system), std::move(solution)};
}

int Commands::runExport() {
  const auto solved = solvedWithIntervals("nothing exported");
  if (!solved) return 1;
  exportIntervals(solved->model, solved->system, solved->solution, format_, output_);
  std::cout << "wrote " << output_ << " (" << format_ << ")\n";
  return 0;
}

int Commands::runCheckMesh() {
  const auto solved = solvedWithIntervals("nothing to mesh");
  if (!solved) return 1;
  const auto& [model, system, solution] = *solved;
  GmshCheckOptions options;
  options.gmsh = gmsh_;
  options.timeLimitSeconds = gmshTimeLimit_;
  const GmshCheckResult check = checkWithGmsh(model, system, solution, options);
  std::cout << model.source() << ": " << gmshCheckSummary(check) << "\n";
  for (const std::string& p : check.problems) std::cout << "  " << p << "\n";
  for (const std::string& p : check.gmshShortfalls)
    std::cout << "  gmsh's shortfall: " << p << "\n";
  if (!check.passed())
    std::cerr << "error: the Gmsh mesh differs from the assignment in " << check.problems.size()
              << " ways\n";
  return check.passed() ? 0 : 1;
}

int Commands::runExportStep() {
  writeStep(modelArgument(), output_);
  std::cout << "wrote " << output_ << "\n";
  return 0;
}

}  // namespace iastudio::cli
