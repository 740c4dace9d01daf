#include "iastudio/export.h"

#include <cctype>

#include "iastudio/by_id.h"
#include "iastudio/constraint_json.h"
#include "iastudio/error.h"
#include "iastudio/files.h"
#include "iastudio/model_io.h"
#include "iastudio/solve_report.h"

#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

namespace iastudio {

namespace {

std::string boxArgs(const BoundingBox& b, double tol) {
  std::ostringstream s;
  s << std::setprecision(12) << b.min.x - tol << ", " << b.min.y - tol << ", " << b.min.z - tol
    << ", " << b.max.x + tol << ", " << b.max.y + tol << ", " << b.max.z + tol;
  return s.str();
}

std::string matches(const BoundingBox& b, double tol) {
  std::ostringstream s;
  s << std::setprecision(12) << "Fabs(bb(0) - " << b.min.x << ") < " << tol << " && Fabs(bb(1) - "
    << b.min.y << ") < " << tol << " && Fabs(bb(2) - " << b.min.z << ") < " << tol
    << " && Fabs(bb(3) - " << b.max.x << ") < " << tol << " && Fabs(bb(4) - " << b.max.y << ") < "
    << tol << " && Fabs(bb(5) - " << b.max.z << ") < " << tol;
  return s.str();
}

}  // namespace

std::string gmshGeo(const Model& model, const ConstraintSystem& system,
                    const std::vector<long>& intervals, const std::string& stepPath) {
  const double tol = 1e-5 * std::max(1.0, model.boundingBox().diagonal());
  std::ostringstream g;
  g << "// IA Studio: intervals for " << model.source() << "\n"
    << "SetFactory(\"OpenCASCADE\");\n"
    << "Merge \"" << stepPath << "\";\n"
    << "Mesh.RecombineAll = 0;\n"
    << "ia_matched = 0;\n";
  for (const Curve& c : model.curves()) {
    const long k = intervalOf(intervals, c.id);
    g << "// curve " << c.id << ": " << k << " intervals\n"
      << "ia() = Curve In BoundingBox{" << boxArgs(c.box, tol) << "};\n"
      << "For ia_i In {0 : #ia() - 1}\n"
      << "  bb() = BoundingBox Curve{ia(ia_i)};\n"
      << "  If (" << matches(c.box, tol) << ")\n"
      << "    Transfinite Curve{ia(ia_i)} = " << k + 1 << ";\n"
      << "    ia_matched += 1;\n"
      << "  EndIf\n"
      << "EndFor\n";
  }
  for (const SurfaceAnalysis& a : system.surfaces) {
    const bool structured = a.scheme == Scheme::Map ||
                            (a.scheme == Scheme::Submap && a.corners == 4 && a.loops.size() == 1);
    if (!structured) continue;
    const Surface& s = model.surface(a.surface);
    // Gmsh cannot make a periodic face (a seam walked twice in its loop) transfinite: it sees the
    // two rims as a face with a hole. Its curves still get their node counts.
    bool seamed = false;
    for (Id loopId : s.loops) {
      const auto& uses = model.loop(loopId).uses;
      for (size_t i = 0; i < uses.size(); ++i)
        for (size_t k = i + 1; k < uses.size(); ++k)
          seamed = seamed || uses[i].curve == uses[k].curve;
    }
    if (seamed) {
      g << "// surface " << s.id << ": " << schemeName(a.scheme)
        << " but periodic (seam): not transfinite in Gmsh\n";
      continue;
    }
    g << "// surface " << s.id << ": " << schemeName(a.scheme) << "\n";
    // Gmsh finds the corners itself only on a boundary of 3 or 4 vertices; otherwise it is told
    // our corners, in loop order, each found as the Gmsh point at its position.
    const Loop& outer = model.loop(a.loops[0].loop);
    const bool namedCorners = outer.vertices.size() > 4;
    if (namedCorners) {
      g << "ia_c() = {};\n";
      for (size_t k = 0; k < outer.vertices.size(); ++k) {
        if (a.loops[0].vertexTypes[k] != VertexType::Corner) continue;
        const Vec3& p = model.vertex(outer.vertices[k]).point;
        g << "ia_c() += Point In BoundingBox{" << boxArgs(BoundingBox{p, p}, tol) << "};\n";
      }
    }
    g << "ia() = Surface In BoundingBox{" << boxArgs(s.box, tol) << "};\n"
      << "For ia_i In {0 : #ia() - 1}\n"
      << "  bb() = BoundingBox Surface{ia(ia_i)};\n"
      << "  If (" << matches(s.box, tol) << ")\n"
      << "    Transfinite Surface{ia(ia_i)}" << (namedCorners ? " = {ia_c()}" : "") << ";\n"
      << "    Recombine Surface{ia(ia_i)};\n"
      << "  EndIf\n"
      << "EndFor\n";
  }
  g << "If (ia_matched != " << model.curves().size() << ")\n"
    << "  Error(\"IA Studio: %g of " << model.curves().size()
    << " curves found by geometry\", ia_matched);\n"
    << "EndIf\n";
  return g.str();
}

std::string cubitJournal(const Model& model, const ConstraintSystem& system,
                         const std::vector<long>& intervals, const std::string& stepPath) {
  std::ostringstream j;
  j << "## IA Studio: intervals for " << model.source() << "\n"
    << "reset\n"
    << "import step \"" << stepPath << "\" heal\n";
  for (const Curve& c : model.curves()) {
    const CurveGoal& g = system.curves[c.id];
    j << std::setprecision(8) << "curve " << c.id << " interval " << intervalOf(intervals, c.id)
      << "\n";
    j << "curve " << c.id << " scheme equal\n";
    if (g.firmness == Firmness::Hard) j << "curve " << c.id << " interval hard\n";
    j << "## curve " << c.id << " midpoint " << c.midpoint.x << " " << c.midpoint.y << " "
      << c.midpoint.z << "\n";
  }
  for (const SurfaceAnalysis& a : system.surfaces)
    j << "surface " << a.surface << " scheme " << schemeName(a.scheme) << "\n";
  for (const VolumeSweep& sweep : system.sweeps) {
    j << "volume " << sweep.spec.volume << " scheme sweep source surface";
    for (Id s : sweep.spec.sources) j << " " << s;
    j << " target surface";
    for (Id t : sweep.spec.targets) j << " " << t;
    j << "\n";
  }
  j << "mesh volume all\n";
  return j.str();
}

std::string solutionJson(const Model& model, const ConstraintSystem& system,
                         const ModelSolution& solution) {
  using nlohmann::ordered_json;
  const SolveResult& r = solution.result;
  ordered_json out;
  out["model"] = model.source();
  // The solve's own report (status, time, proved bound, presolve sizes) first, its components
  // after the rows.
  const ordered_json report = ordered_json::parse(solveReportJson(r));
  for (auto it = report.begin(); it != report.end(); ++it)
    if (it.key() != "components") out[it.key()] = it.value();
  ordered_json curves = ordered_json::array();
  for (const Curve& c : model.curves()) {
    const CurveGoal& g = system.curves[c.id];
    curves.push_back(
        {{"id", c.id},
         {"midpoint", {c.midpoint.x, c.midpoint.y, c.midpoint.z}},
         {"length", c.length},
         {"goal", g.goal},
         {"firmness", firmnessName(g.firmness)},
         {"intervals", r.x.empty() ? ordered_json(nullptr) : ordered_json(intervalOf(r.x, c.id))}});
  }
  out["curves"] = curves;
  ordered_json rows = ordered_json::array();
  for (const ConstraintRow& row : system.rows)
    rows.push_back(
        {{"id", row.id},
         {"kind", rowKindName(row.origin.kind)},
         {"text", row.text},
         {"satisfied", r.x.empty() ? ordered_json(nullptr) : ordered_json(row.satisfiedBy(r.x))}});
  out["constraints"] = rows;
  out["overlap_rows_added"] = solution.overlapRowsAdded;
  out["components"] = report.at("components");
  const ordered_json sweeps = ordered_json::parse(sweepsToJson(system));
  for (const char* key : {"linking_sets", "groups", "paths"}) out[key] = sweeps.at(key);
  return out.dump(2) + "\n";
}

namespace {
/// Whether gmsh and Cubit can read the model's own file: a plain STEP file. Examples, BREP files
/// (Cubit imports no BREP) and gzipped STEP (gmsh parses a .gz as a script and never ends) get a
/// STEP copy beside the output instead; ids survive the STEP write (model_io.h).
bool plainStepFile(const std::string& source) {
  std::string ext = std::filesystem::path(source).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return source.rfind("example:", 0) != 0 && (ext == ".step" || ext == ".stp");
}
}  // namespace

void exportIntervals(const Model& model, const ConstraintSystem& system,
                     const ModelSolution& solution, const std::string& format,
                     const std::string& output) {
  if (format != "cubit" && format != "gmsh" && format != "json")
    throw InputError("export format '" + format + "': use cubit, gmsh or json");
  const std::vector<long>& intervals = solution.result.x;
  if (intervals.empty())
    throw InputError(model.source() + ": " + solveStatusName(solution.result.status) +
                     ", no intervals to export");
  std::string step = std::filesystem::absolute(model.source()).string();
  // The STEP copy and the file that names it are written as a pair: both complete on disk before
  // either replaces an old one, then renamed one after the other.
  std::optional<PendingFile> stepCopy;
  if (!plainStepFile(model.source()) && format != "json") {
    step = std::filesystem::absolute(output + ".step").string();
    stepCopy.emplace(step);  // fails early, naming the path, when it cannot be written
    writeStep(model, *stepCopy);
  }
  const std::string text = format == "gmsh"    ? gmshGeo(model, system, intervals, step)
                           : format == "cubit" ? cubitJournal(model, system, intervals, step)
                                               : solutionJson(model, system, solution);
  PendingFile out(output);
  writeWhole(out, text);
  if (stepCopy) stepCopy->flush();
  out.flush();
  if (stepCopy) stepCopy->commit();
  out.commit();
}

}  // namespace iastudio
