// Every STEP/BREP solid on the machine (or the files given), as a user would bring it: its
// volumes and curves, how many volumes the automatic sweep sweeps (and the first unswept
// volume's reason), the solve's status, time and largest ratio with those sweeps (the other
// volumes on their surface schemes), and Gmsh's verdict on the answer (gmsh_check.h:
// every curve our intervals, every face quads). A Markdown table.
// Usage: iastudio-bench-real-files [--time-limit S] [--gmsh-time-limit S] [--no-gmsh]
//                                  [--output results.md] [--root DIR] [FILE...]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/gmsh_check.h"
#include "iastudio/model_io.h"
#include "iastudio/model_problem.h"
#include "iastudio/model_solve.h"
#include "iastudio/problem_json.h"
#include "timing.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

bool modelFile(const fs::path& p) {
  std::string name = p.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* ext : {".step", ".stp", ".brep", ".step.gz", ".stp.gz"})
    if (name.size() > std::string(ext).size() &&
        name.compare(name.size() - std::string(ext).size(), std::string::npos, ext) == 0)
      return true;
  return false;
}

/// The first line, and the second when the first only introduces a list ("no sweep direction
/// fits:" then the first direction's refusal).
std::string firstLine(const std::string& text) {
  const size_t end = text.find('\n');
  if (end == std::string::npos || text[end - 1] != ':') return text.substr(0, end);
  const size_t next = text.find('\n', end + 1);
  return text.substr(0, end) + " " + text.substr(end + 1, next - end - 1);
}

std::string cell(std::string text) {  // one Markdown cell
  std::replace(text.begin(), text.end(), '|', '/');
  return text.size() > 220 ? text.substr(0, 217) + "..." : text;
}

/// "all quads (160 faces, 2,188 quads)", or the count of faces Gmsh left with triangles although
/// their boundaries are even, or the first way the mesh breaks the assignment.
std::string gmshVerdict(const GmshCheckResult& c) {
  std::ostringstream s;
  if (!c.passed()) {
    s << "fails (" << c.problems.size() << "): " << c.problems.front();
  } else if (!c.gmshShortfalls.empty()) {
    s << "curves agree; " << c.facesAllQuads << " of " << c.faces << " faces quads, "
      << c.gmshShortfalls.size() << " with " << c.triangles
      << " triangles though even (Gmsh's recombination)";
  } else {
    s << "all quads (" << c.faces << " faces, " << c.quads << " quads)";
  }
  return cell(s.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Every STEP/BREP solid on the machine: sweepable, solve status and time"};
  double limit = 5, gmshLimit = 120;
  bool noGmsh = false;
  std::string output, root = "/usr/share";
  std::vector<std::string> files;
  app.add_option("--time-limit", limit, "solver time limit per model, seconds");
  app.add_option("--gmsh-time-limit", gmshLimit, "gmsh's time limit per model, seconds");
  app.add_flag("--no-gmsh", noGmsh, "skip the Gmsh check");
  app.add_option("--output", output, "write the Markdown table here");
  app.add_option("--root", root, "folder searched when no file is given");
  std::string problems;
  app.add_option("--write-problems", problems,
                 "also write each model's interval problem (ia-problem/1) here, for "
                 "iastudio-bench-solver --set files");
  app.add_option("FILE", files, "model files");
  CLI11_PARSE(app, argc, argv);
  if (files.empty()) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(
             root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec))
      if (!ec && it->is_regular_file(ec) && modelFile(it->path()))
        files.push_back(it->path().string());
    std::sort(files.begin(), files.end());
  }
  std::ostringstream table;
  table
      << "| file | volumes | curves | import s | automatic sweep | solved with | status | max f | "
         "solve s | gmsh check | gmsh s |\n| --- | ---: | ---: | ---: | --- | --- | --- | ---: | "
         "---: | --- | ---: |\n";
  int sweepable = 0, solved = 0, read = 0, agreed = 0, allQuads = 0;
  size_t volumes = 0, sweptVolumes = 0;
  for (const std::string& file : files) {
    const std::string shown = fs::path(file).lexically_relative(root).string();
    table << "| " << (shown.empty() || shown.rfind("..", 0) == 0 ? file : shown) << " | ";
    Model model;
    try {
      const double t = bench::seconds([&] { model = importModel(file); });
      ++read;
      table << model.volumes().size() << " | " << model.curves().size() << " | " << t << " | ";
    } catch (const std::exception& e) {
      table << "- | - | - | not read: " << cell(firstLine(e.what()))
            << " | - | - | - | - | - | - |\n";
      continue;
    }
    Settings settings;
    for (const Volume& v : model.volumes()) settings.sweeps[v.id].automatic = true;
    ConstraintSystem system;
    try {
      system = buildConstraintSystem(model, settings);
    } catch (const InputError& e) {
      table << "- | refused: " << cell(firstLine(e.what())) << " | - | - | - | - | - |\n";
      continue;
    }
    const size_t swept = system.sweeps.size();
    sweptVolumes += swept;
    volumes += model.volumes().size();
    if (system.unswept.empty()) {
      ++sweepable;
      table << "every volume | ";
    } else {
      table << swept << " of " << model.volumes().size()
            << " volumes; first unswept: " << cell(firstLine(system.unswept.front())) << " | ";
    }
    const std::string how = swept == 0 ? "surface schemes" : "sweeps";
    if (!problems.empty()) {
      fs::create_directories(problems);
      Problem problem = problemFromSystem(model, system);
      problem.name = fs::path(file).filename().string();
      std::ofstream(fs::path(problems) / (problem.name + ".json")) << problemToJson(problem);
    }
    const ModelSolution s = solveModel(model, system, limit);
    const SolveStatus st = s.result.status;
    solved += st == SolveStatus::Optimal || st == SolveStatus::Feasible;
    table << how << " | " << solveStatusName(st) << " | "
          << (s.result.x.empty()
                  ? std::string("-")
                  : std::to_string(s.result.ratios.empty() ? 1 : s.result.ratios.front()))
          << " | " << s.result.seconds << " | ";
    if (s.result.x.empty() || noGmsh) {
      table << "- | - |\n";
    } else {
      GmshCheckOptions options;
      options.timeLimitSeconds = gmshLimit;
      try {
        const GmshCheckResult check = checkWithGmsh(model, system, s, options);
        agreed += check.passed();
        allQuads += check.allQuads();
        table << gmshVerdict(check) << " | " << check.seconds << " |\n";
      } catch (const std::exception& e) {
        table << "not run: " << cell(firstLine(e.what())) << " | - |\n";
      }
    }
    std::cerr << file << ": " << solveStatusName(st) << "\n";
  }
  table << "\n"
        << files.size() << " files, " << read << " read, " << sweepable
        << " swept automatically in every volume (" << sweptVolumes << " of " << volumes
        << " volumes swept), " << solved
        << " with a checked answer (optimal or feasible); Gmsh: " << agreed
        << " meshed with every curve's intervals and no odd face, " << allQuads << " all quads.\n";
  std::cout << table.str();
  if (!output.empty()) std::ofstream(output) << table.str();
}
