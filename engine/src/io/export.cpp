#include "iastudio/export.h"

#include <algorithm>
#include <cctype>
#include <cmath>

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

std::string coords(const Vec3& p) {
  std::ostringstream s;
  s << std::setprecision(12) << p.x << ", " << p.y << ", " << p.z;
  return s.str();
}

std::string boxArgs(const BoundingBox& b, double margin) {
  const Vec3 m{margin, margin, margin};
  return coords(b.min - m) + ", " + coords(b.max + m);
}

/// .geo code leaving in ia() the Gmsh entities of `kind` ("Curve") whose box lies in `box` grown
/// by `margin`, or all of them when there are none (or our box is empty: a degenerate entity).
std::string candidates(const char* kind, const BoundingBox& box, double margin) {
  const std::string all = std::string("ia() = ") + kind + "{:};\n";
  if (box.empty() || !std::isfinite(box.diagonal())) return all;
  return std::string("ia() = ") + kind + " In BoundingBox{" + boxArgs(box, margin) + "};\n" +
         "If (#ia() == 0)\n  " + all + "EndIf\n";
}

/// .geo code that leaves in ia_d how far Gmsh's box bb() is from `b` (sum over the 6 bounds).
std::string boxDistance(const BoundingBox& b) {
  if (b.empty() || !std::isfinite(b.diagonal())) return "    ia_d = 0;\n";
  std::ostringstream s;
  s << std::setprecision(12) << "    ia_d = Fabs(bb(0) - " << b.min.x << ") + Fabs(bb(1) - "
    << b.min.y << ") + Fabs(bb(2) - " << b.min.z << ") + Fabs(bb(3) - " << b.max.x
    << ") + Fabs(bb(4) - " << b.max.y << ") + Fabs(bb(5) - " << b.max.z << ");\n";
  return s.str();
}

/// A .geo condition: point q() lies within `tol` of p.
std::string near(const char* q, const Vec3& p, double tol) {
  std::ostringstream s;
  s << std::setprecision(12) << "Sqrt((" << q << "(0) - " << p.x << ")^2 + (" << q << "(1) - "
    << p.y << ")^2 + (" << q << "(2) - " << p.z << ")^2) < " << tol;
  return s.str();
}

/// Where volumes touch without being merged, their curves coincide: each volume is found in Gmsh
/// first (nearest box) and its curves listed in ia_v<id>(), so a curve is sought among its own
/// volume's only. A merged model has no such pairs (a merge shares every contact), and Gmsh's
/// loose boxes of spline solids nested in holes (a bolt in a plate) can pick the wrong volume:
/// it is not split by volume (volumesApart).
void findVolume(std::ostringstream& g, const Model& model, const Volume& v, double pointTol) {
  const BoundingBox box = volumeBox(model, v);
  g << "// volume " << v.id << "\n"
    << "ia_vol = -1;\n"
    << "ia_best = 1e300;\n"
    << candidates("Volume", box, box.diagonal() + pointTol) << "For ia_i In {0 : #ia() - 1}\n"
    << "  bb() = BoundingBox Volume{ia(ia_i)};\n"
    << boxDistance(box) << "  If (ia_d < ia_best)\n"
    << "    ia_best = ia_d;\n"
    << "    ia_vol = ia(ia_i);\n"
    << "  EndIf\n"
    << "EndFor\n"
    << "ia_v" << v.id << "() = {};\n"
    << "If (ia_vol >= 0)\n"
    << "  ia_v" << v.id << "() = Abs(Boundary{Boundary{Volume{ia_vol};}});\n"
    << "EndIf\n";
}

/// Finds our curve among Gmsh's: the candidates are the curves whose box lies in ours grown by
/// the curve's own size, and when none of those fits, every curve (Gmsh's boxes of arcs,
/// B-splines and tolerant edges are loose, so a box test alone misses them); of those whose end
/// points are our end vertices and not taken by an earlier curve, the one whose box is nearest
/// ours. Leaves its tag in ia_c<id> (-1: none) and marks it taken.
void findCurve(std::ostringstream& g, const Model& model, const Curve& c, double pointTol,
               bool volumesApart) {
  const Vec3 a = model.vertex(c.start).point, b = model.vertex(c.end).point;
  const bool byVolume = volumesApart && !c.surfaces.empty();
  const std::string volume =
      byVolume ? "ia_v" + std::to_string(model.surface(c.surfaces.front()).volume) : "";
  const std::string name = "ia_c" + std::to_string(c.id);
  std::ostringstream scan;
  scan << "For ia_i In {0 : #ia() - 1}\n"
       << "  ia_p() = PointsOf{Curve{ia(ia_i)};};\n"
       << "  ia_a() = Point{ia_p(0)};\n"
       << "  ia_b() = Point{ia_p(#ia_p() - 1)};\n"
       << "  ia_ok = ((" << near("ia_a", a, pointTol) << " && " << near("ia_b", b, pointTol)
       << ") || (" << near("ia_a", b, pointTol) << " && " << near("ia_b", a, pointTol)
       << ")) && !ia_taken(ia(ia_i));\n";
  if (byVolume)
    scan << "  ia_in = 0;\n"
         << "  For ia_k In {0 : #" << volume << "() - 1}\n"
         << "    ia_in = ia_in || " << volume << "(ia_k) == ia(ia_i);\n"
         << "  EndFor\n"
         << "  ia_ok = ia_ok && ia_in;\n";
  scan << "  If (ia_ok)\n"
       << "    bb() = BoundingBox Curve{ia(ia_i)};\n"
       << boxDistance(c.box) << "    If (ia_d < ia_best)\n"
       << "      ia_best = ia_d;\n"
       << "      " << name << " = ia(ia_i);\n"
       << "    EndIf\n"
       << "  EndIf\n"
       << "EndFor\n";
  g << name << " = -1;\n"
    << "ia_best = 1e300;\n";
  if (!c.box.empty() && std::isfinite(c.box.diagonal()))
    g << "ia() = Curve In BoundingBox{" << boxArgs(c.box, c.box.diagonal() + pointTol) << "};\n"
      << scan.str();
  g << "If (" << name << " < 0)\n"
    << "  ia() = Curve{:};\n"
    << scan.str() << "EndIf\n";
}

/// Finds our surface among Gmsh's as the one bounded by exactly the Gmsh curves found for ours
/// (nearest box among several); leaves its tag in ia_s (-1: none). Like curves, the candidates
/// in our box first, then every surface: Gmsh's boxes of spline faces can be far larger than
/// the face (a half cylinder's reaching 200 units past it).
void findSurface(std::ostringstream& g, const Model& model, const Surface& s, double pointTol) {
  const std::vector<Id> curves = surfaceCurves(model, s);
  std::ostringstream scan;
  scan << "For ia_i In {0 : #ia() - 1}\n"
       << "  ia_have() = Abs(Boundary{Surface{ia(ia_i)};});\n"
       << "  ia_same = 1;\n"
       << "  For ia_k In {0 : #ia_have() - 1}\n"
       << "    ia_in = 0;\n"
       << "    For ia_m In {0 : #ia_want() - 1}\n"
       << "      ia_in = ia_in || ia_have(ia_k) == ia_want(ia_m);\n"
       << "    EndFor\n"
       << "    ia_same = ia_same && ia_in;\n"
       << "  EndFor\n"
       << "  For ia_m In {0 : #ia_want() - 1}\n"
       << "    ia_in = 0;\n"
       << "    For ia_k In {0 : #ia_have() - 1}\n"
       << "      ia_in = ia_in || ia_have(ia_k) == ia_want(ia_m);\n"
       << "    EndFor\n"
       << "    ia_same = ia_same && ia_in;\n"
       << "  EndFor\n"
       << "  If (ia_same)\n"
       << "    bb() = BoundingBox Surface{ia(ia_i)};\n"
       << boxDistance(s.box) << "    If (ia_d < ia_best)\n"
       << "      ia_best = ia_d;\n"
       << "      ia_s = ia(ia_i);\n"
       << "    EndIf\n"
       << "  EndIf\n"
       << "EndFor\n";
  g << "ia_want() = {";
  for (size_t k = 0; k < curves.size(); ++k) g << (k ? ", " : "") << "ia_c" << curves[k];
  g << "};\n"
    << "ia_s = -1;\n"
    << "ia_best = 1e300;\n";
  if (!s.box.empty() && std::isfinite(s.box.diagonal()))
    g << "ia() = Surface In BoundingBox{" << boxArgs(s.box, s.box.diagonal() + pointTol) << "};\n"
      << scan.str();
  g << "If (ia_s < 0)\n"
    << "  ia() = Surface{:};\n"
    << scan.str() << "EndIf\n";
}

}  // namespace

std::string gmshGeo(const Model& model, const ConstraintSystem& system,
                    const std::vector<long>& intervals, const std::string& geometryPath) {
  const double pointTol = 1e-4 * std::max(1e-3, model.boundingBox().diagonal());
  std::ostringstream g;
  g << "// IA Studio: intervals for " << model.source() << "\n"
    << "SetFactory(\"OpenCASCADE\");\n"
    << "Merge \"" << geometryPath << "\";\n"
    << "// Quads on every face: mapped faces transfinite (below), the others triangulated and\n"
    << "// recombined by Blossom's perfect matching, which keeps the curves' node counts (Gmsh's\n"
    << "// full-quad variants subdivide every curve). It needs an even boundary (every quad has 4\n"
    << "// edges, each interior edge shared by 2), which our rows give every face.\n"
    << "Mesh.Algorithm = 6;\n"
    << "Mesh.RecombineAll = 1;\n"
    << "Mesh.RecombinationAlgorithm = 1;\n"
    << "ia_matched = 0;\n"
    << "// ia_taken(tag): 1 once a Gmsh curve is ours, so two of ours never take one curve\n"
    << "ia_all() = Curve{:};\n"
    << "ia_top = 0;\n"
    << "For ia_i In {0 : #ia_all() - 1}\n"
    << "  If (ia_all(ia_i) > ia_top)\n"
    << "    ia_top = ia_all(ia_i);\n"
    << "  EndIf\n"
    << "EndFor\n"
    << "ia_taken() = {};\n"
    << "For ia_i In {0 : ia_top}\n"
    << "  ia_taken() += 0;\n"
    << "EndFor\n";
  const bool volumesApart = model.volumes().size() > 1 && !anyMergedSurface(model);
  if (volumesApart)
    for (const Volume& v : model.volumes()) findVolume(g, model, v, pointTol);
  for (const Curve& c : model.curves()) {
    g << "// curve " << c.id << ": " << intervalOf(intervals, c.id) << " intervals\n";
    findCurve(g, model, c, pointTol, volumesApart);
    g << "If (ia_c" << c.id << " >= 0)\n"
      << "  Transfinite Curve{ia_c" << c.id << "} = " << intervalOf(intervals, c.id) + 1 << ";\n"
      << "  ia_matched += 1;\n"
      << "  ia_taken(ia_c" << c.id << ") = 1;\n"
      << "EndIf\n";
  }
  for (const SurfaceAnalysis& a : system.surfaces) {
    const bool structured = a.scheme == Scheme::Map ||
                            (a.scheme == Scheme::Submap && a.corners == 4 && a.loops.size() == 1);
    if (!structured) continue;
    const Surface& s = model.surface(a.surface);
    // Gmsh cannot make a periodic face (a seam walked twice in its loop) transfinite: it sees the
    // two rims as a face with a hole. Blossom recombination still makes it quads.
    if (periodicSurface(model, s)) {
      g << "// surface " << s.id << ": " << schemeName(a.scheme)
        << " but periodic (seam): recombined, not transfinite in Gmsh\n";
      continue;
    }
    g << "// surface " << s.id << ": " << schemeName(a.scheme) << "\n";
    findSurface(g, model, s, pointTol);
    // Gmsh finds the corners of a transfinite face itself only on a boundary of 3 or 4 vertices;
    // otherwise it is told our corners, in loop order: each the end point of the Gmsh curve
    // found for the curve leaving it that lies at its position.
    const Loop& outer = model.loop(a.loops[0].loop);
    const bool namedCorners = outer.vertices.size() > 4;
    if (namedCorners) {
      g << "ia_corners() = {};\n";
      for (size_t k = 0; k < outer.vertices.size(); ++k) {
        if (a.loops[0].vertexTypes[k] != VertexType::Corner) continue;
        const Vec3& p = model.vertex(outer.vertices[k]).point;
        g << "If (ia_c" << outer.uses[k].curve << " >= 0)\n"
          << "  ia_p() = PointsOf{Curve{ia_c" << outer.uses[k].curve << "};};\n"
          << "  For ia_k In {0 : #ia_p() - 1}\n"
          << "    ia_a() = Point{ia_p(ia_k)};\n"
          << "    If (" << near("ia_a", p, pointTol) << ")\n"
          << "      ia_corners() += ia_p(ia_k);\n"
          << "    EndIf\n"
          << "  EndFor\n"
          << "EndIf\n";
      }
    }
    g << "If (ia_s >= 0" << (namedCorners ? " && #ia_corners() == 4" : "") << ")\n"
      << "  Transfinite Surface{ia_s}" << (namedCorners ? " = {ia_corners()}" : "") << ";\n"
      << "  Recombine Surface{ia_s};\n"  // quads even with Mesh.RecombineAll = 0
      << "EndIf\n";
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
  // A merged model: Cubit shares the surfaces and curves itself (a STEP holds the volumes
  // apart, model_io.h); the ids below are IA Studio's, each curve's midpoint beside it.
  if (anyMergedSurface(model))
    j << "imprint all\n"
      << "merge all\n";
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
  for (const char* key : {"linking_sets", "groups", "paths", "unswept"}) out[key] = sweeps.at(key);
  return out.dump(2) + "\n";
}

namespace {
/// Whether Cubit can read the model's own file: a plain STEP file. Examples, BREP files (Cubit
/// imports no BREP) and gzipped STEP get a STEP copy beside the output instead.
bool plainStepFile(const std::string& source) {
  const std::string ext = lowerExtension(source);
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
  // Gmsh reads our own shape as BREP (the same shape read back, so the same ids; gmsh parses a
  // .gz as a script and never ends); Cubit a plain STEP model's own file, else a STEP copy.
  std::string geometry = std::filesystem::absolute(model.source()).string();
  // The copy and the file that names it are written as a pair: both complete on disk before
  // either replaces an old one, then renamed one after the other.
  std::optional<PendingFile> copy;
  if (format == "gmsh") {
    geometry = std::filesystem::absolute(output + ".brep").string();
    copy.emplace(geometry);  // fails early, naming the path, when it cannot be written
    writeBrep(model, *copy);
  } else if (format == "cubit" && !plainStepFile(model.source())) {
    geometry = std::filesystem::absolute(output + ".step").string();
    copy.emplace(geometry);
    writeStep(model, *copy);
  }
  const std::string text = format == "gmsh"    ? gmshGeo(model, system, intervals, geometry)
                           : format == "cubit" ? cubitJournal(model, system, intervals, geometry)
                                               : solutionJson(model, system, solution);
  PendingFile out(output);
  writeWhole(out, text);
  if (copy) copy->flush();
  out.flush();
  if (copy) copy->commit();
  out.commit();
}

}  // namespace iastudio
