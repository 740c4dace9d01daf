#include "iastudio/gmsh_check.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "iastudio/by_id.h"
#include "iastudio/error.h"
#include "iastudio/export.h"
#include "iastudio/solver.h"

namespace iastudio {

namespace fs = std::filesystem;

namespace {

/// What the check reads of a Gmsh mesh (MSH 4.1, ASCII).
struct GmshMesh {
  std::map<int, Vec3> points;
  struct Entity {
    BoundingBox box;
    std::vector<int> bounds;  ///< points of a curve, curves of a surface (signs dropped)
    std::vector<Vec3> nodes;  ///< interior mesh nodes
    long quads = 0, triangles = 0, others = 0;
  };
  std::map<int, Entity> curves, surfaces, volumes;
};

GmshMesh readMsh(const fs::path& path) {
  GmshMesh mesh;
  std::ifstream in(path);
  std::string line;
  auto readEntity = [](std::istream& s) {
    GmshMesh::Entity e;
    double v[6];
    for (double& x : v) s >> x;
    e.box.add({v[0], v[1], v[2]});
    e.box.add({v[3], v[4], v[5]});
    long physicals = 0, bounds = 0, tag = 0;
    s >> physicals;
    for (long k = 0; k < physicals; ++k) s >> tag;
    s >> bounds;
    for (long k = 0; k < bounds; ++k) {
      s >> tag;
      e.bounds.push_back(static_cast<int>(std::labs(tag)));
    }
    return e;
  };
  while (std::getline(in, line)) {
    if (line == "$Entities") {
      long points = 0, curves = 0, surfaces = 0, volumes = 0;
      in >> points >> curves >> surfaces >> volumes;
      std::getline(in, line);
      for (long i = 0; i < points + curves + surfaces + volumes; ++i) {
        std::getline(in, line);
        std::istringstream s(line);
        int tag = 0;
        s >> tag;
        if (i < points) {
          Vec3 p;
          s >> p.x >> p.y >> p.z;
          mesh.points[tag] = p;
        } else {
          auto& entities = i < points + curves              ? mesh.curves
                           : i < points + curves + surfaces ? mesh.surfaces
                                                            : mesh.volumes;
          entities[tag] = readEntity(s);
        }
      }
    } else if (line == "$Nodes") {
      long blocks = 0, nodes = 0, lo = 0, hi = 0;
      in >> blocks >> nodes >> lo >> hi;
      for (long b = 0; b < blocks && in; ++b) {
        int dim = 0, tag = 0, parametric = 0;
        long n = 0;
        in >> dim >> tag >> parametric >> n;
        std::getline(in, line);
        for (long k = 0; k < n; ++k) std::getline(in, line);  // node tags
        for (long k = 0; k < n; ++k) {
          std::getline(in, line);
          if (dim != 1) continue;
          std::istringstream s(line);
          Vec3 p;
          s >> p.x >> p.y >> p.z;
          mesh.curves[tag].nodes.push_back(p);
        }
      }
    } else if (line == "$Elements") {
      long blocks = 0, elements = 0, lo = 0, hi = 0;
      in >> blocks >> elements >> lo >> hi;
      for (long b = 0; b < blocks && in; ++b) {
        int dim = 0, tag = 0, type = 0;
        long n = 0;
        in >> dim >> tag >> type >> n;
        std::getline(in, line);
        for (long k = 0; k < n; ++k) std::getline(in, line);
        if (dim != 2) continue;
        GmshMesh::Entity& s = mesh.surfaces[tag];
        (type == 3 ? s.quads : type == 2 ? s.triangles : s.others) += n;
      }
    }
  }
  return mesh;
}

double distanceToSegment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

double distanceToPolyline(Vec3 p, const std::vector<Vec3>& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < polyline.size(); ++k)
    best = std::min(best, distanceToSegment(p, polyline[k], polyline[k + 1]));
  if (polyline.size() == 1) best = norm(p - polyline[0]);
  return best;
}

/// Our vertices at a point (several where volumes touch without being merged), found through a
/// grid of cells of the tolerance's size.
class VertexFinder {
 public:
  VertexFinder(const Model& model, double tol) : model_(model), tol_(tol) {
    for (const Vertex& v : model.vertices()) cells_[cell(v.point)].push_back(v.id);
  }
  [[nodiscard]] std::vector<Id> find(Vec3 p) const {
    const auto [i, j, k] = cell(p);
    std::vector<Id> found;
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = j - 1; b <= j + 1; ++b)
        for (long c = k - 1; c <= k + 1; ++c) {
          const auto it = cells_.find({a, b, c});
          if (it == cells_.end()) continue;
          for (Id v : it->second)
            if (norm(model_.vertex(v).point - p) <= tol_) found.push_back(v);
        }
    std::sort(found.begin(), found.end());
    return found;
  }

 private:
  using Cell = std::tuple<long, long, long>;
  [[nodiscard]] Cell cell(Vec3 p) const {
    return {std::lround(std::floor(p.x / tol_)), std::lround(std::floor(p.y / tol_)),
            std::lround(std::floor(p.z / tol_))};
  }
  const Model& model_;
  double tol_;
  std::map<Cell, std::vector<Id>> cells_;
};

std::string shellQuoted(const fs::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

/// A folder of its own under TMPDIR, removed with everything in it.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "iastudio-gmsh-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw InputError("cannot make a folder in " + pattern);
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

double boxDistance(const BoundingBox& a, const BoundingBox& b) {
  return norm(a.min - b.min) + norm(a.max - b.max);
}

/// A candidate pairing of a Gmsh entity with one of ours, and how far apart they are (first by
/// `distance`, then by `tieBreak`).
struct Pairing {
  double distance, tieBreak;
  int tag;
  Id ours;
};

/// Gmsh tag -> our id: the nearest pairings first, each side used once.
std::map<int, Id> nearestFirst(std::vector<Pairing> pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const Pairing& x, const Pairing& y) {
    return std::tie(x.distance, x.tieBreak, x.tag, x.ours) <
           std::tie(y.distance, y.tieBreak, y.tag, y.ours);
  });
  std::map<int, Id> match;
  std::set<Id> taken;
  for (const Pairing& p : pairs)
    if (!match.count(p.tag) && taken.insert(p.ours).second) match[p.tag] = p.ours;
  return match;
}

/// Gmsh curve tag -> our volumes holding it, through Gmsh's volumes matched to ours by the
/// nearest box (each once): touching volumes that are not merged have coincident curves, which
/// only their volumes tell apart. None for a merged model: it has no coincident curves (a merge
/// shares every contact), and nested volumes' boxes (a bolt in a plate) can mislead.
std::map<int, std::set<Id>> volumesOfGmshCurves(const Model& model, const GmshMesh& mesh) {
  if (anyMergedSurface(model)) return {};
  std::vector<Pairing> pairs;
  for (const Volume& v : model.volumes()) {
    const BoundingBox box = volumeBox(model, v);
    for (const auto& [tag, e] : mesh.volumes)
      pairs.push_back({boxDistance(box, e.box), 0.0, tag, v.id});
  }
  const std::map<int, Id> volumeOf = nearestFirst(std::move(pairs));
  std::map<int, std::set<Id>> result;
  for (const auto& [tag, v] : volumeOf)
    for (int s : mesh.volumes.at(tag).bounds) {
      const auto it = mesh.surfaces.find(s);
      if (it == mesh.surfaces.end()) continue;
      for (int c : it->second.bounds) result[c].insert(v);
    }
  return result;
}

/// Gmsh curve tag -> our curve id: each Gmsh curve to a curve of its volume between the same end
/// vertices whose polyline its mesh nodes lie nearest; pairs taken nearest first, each side once.
std::map<int, Id> matchCurves(const Model& model, const GmshMesh& mesh, double tol) {
  const VertexFinder vertices(model, tol);
  const std::map<int, std::set<Id>> volumesOf = volumesOfGmshCurves(model, mesh);
  const auto sameVolume = [&](int tag, const Curve& curve) {
    const auto it = volumesOf.find(tag);
    if (it == volumesOf.end()) return true;
    for (Id v : curveVolumes(model, curve))
      if (it->second.count(v)) return true;
    return false;
  };
  std::vector<Pairing> pairs;
  for (const auto& [tag, e] : mesh.curves) {
    if (e.bounds.empty()) continue;
    const auto at = [&](int p) {
      const auto it = mesh.points.find(p);
      return it == mesh.points.end() ? std::vector<Id>{} : vertices.find(it->second);
    };
    const std::vector<Id> as = at(e.bounds.front()), bs = at(e.bounds.back());
    const auto in = [](const std::vector<Id>& vs, Id v) {
      return std::binary_search(vs.begin(), vs.end(), v);
    };
    for (Id a : as)
      for (Id c : model.curvesOfVertex(a)) {
        const Curve& curve = model.curve(c);
        if (!((curve.start == a && in(bs, curve.end)) || (curve.end == a && in(bs, curve.start))) ||
            !sameVolume(tag, curve))
          continue;
        double worst = 0;
        for (const Vec3& p : e.nodes)
          worst = std::max(worst, distanceToPolyline(p, curve.polyline));
        // A curve of one interval has no interior node: between the same vertices (a line and
        // an arc), Gmsh's box, loose but not that loose, tells them apart.
        if (worst <= 0.1 * curve.length + tol)
          pairs.push_back({worst, boxDistance(curve.box, e.box), tag, c});
      }
  }
  return nearestFirst(std::move(pairs));
}

/// For a mapped face without a seam: the quads a structured mesh has, (sum i) x (sum j).
std::optional<long> structuredQuads(const Model& model, const SurfaceAnalysis& a,
                                    const std::vector<long>& x) {
  if (a.scheme != Scheme::Map || a.loops.size() != 1 ||
      periodicSurface(model, model.surface(a.surface)))
    return std::nullopt;
  const Loop& loop = model.loop(a.loops[0].loop);
  long ni = 0, nj = 0;
  for (size_t k = 0; k < loop.uses.size(); ++k) {
    const long n = intervalOf(x, loop.uses[k].curve);
    if (a.loops[0].labels[k] == Label::PlusI) ni += n;
    if (a.loops[0].labels[k] == Label::PlusJ) nj += n;
  }
  return ni * nj;
}

/// Our surface -> its Gmsh mesh's element counts: each Gmsh surface to ours bounded by the same
/// curves (nearest box centre when several share them). A Gmsh surface that is none of ours is
/// reported in `problems` when given.
std::map<Id, GmshMesh::Entity> facesByOurSurface(const Model& model, const GmshMesh& mesh,
                                                 const std::map<int, Id>& curveOf,
                                                 std::vector<std::string>* problems) {
  std::map<std::vector<Id>, std::vector<Id>> surfacesByCurves;
  for (const Surface& s : model.surfaces())
    surfacesByCurves[surfaceCurves(model, s)].push_back(s.id);
  std::map<Id, GmshMesh::Entity> faces;
  for (const auto& [tag, e] : mesh.surfaces) {
    std::vector<Id> curves;
    for (int c : e.bounds)
      if (curveOf.count(c)) curves.push_back(curveOf.at(c));
    std::sort(curves.begin(), curves.end());
    curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
    const auto it = surfacesByCurves.find(curves);
    if (it == surfacesByCurves.end() || e.bounds.empty()) {
      if (problems) problems->push_back("Gmsh surface " + std::to_string(tag) + " is none of ours");
      continue;
    }
    Id best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (Id s : it->second) {
      const double d = norm(model.surface(s).box.center() - e.box.center());
      if (!faces.count(s) && d < bestDistance) bestDistance = d, best = s;
    }
    if (best != 0) faces[best] = e;
  }
  return faces;
}

/// `timeout` reports a child killed by a signal as 128 + the signal.
constexpr int kAborted = 128 + 6, kSegmentationFault = 128 + 11;

std::string crashName(int exitCode) {
  return exitCode == kAborted ? "aborted" : "segmentation fault";
}

struct GmshRun {
  int exitCode = 0;
  std::vector<std::string> errors;  ///< Gmsh's "Error" lines
  double seconds = 0;
  std::string limit;  ///< the time limit as given to timeout
};

GmshRun runGmsh(const GmshCheckOptions& options, const fs::path& geo, const fs::path& msh,
                const fs::path& log, int dimension = 2) {
  GmshRun run;
  std::ostringstream limit;
  limit << std::max(1.0, std::ceil(options.timeLimitSeconds));
  run.limit = limit.str();
  const std::string command = "timeout -k 5 " + run.limit + " " + shellQuoted(options.gmsh) + " -" +
                              std::to_string(dimension) + " -format msh4 -o " + shellQuoted(msh) +
                              " " + shellQuoted(geo) + " > " + shellQuoted(log) + " 2>&1";
  std::error_code ignored;
  fs::remove(msh, ignored);
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error", 0) == 0) run.errors.push_back(line);
  return run;
}

std::string withCommas(long n) {
  std::string digits = std::to_string(n), out;
  for (size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return out;
}

}  // namespace

GmshCheckResult checkWithGmsh(const Model& model, const ConstraintSystem& system,
                              const ModelSolution& solution, const GmshCheckOptions& options) {
  const std::vector<long>& x = solution.result.x;
  if (x.empty())
    throw InputError(model.source() + ": " + solveStatusName(solution.result.status) +
                     ", no intervals to check");
  GmshCheckResult r;
  r.curves = static_cast<int>(model.curves().size());
  r.faces = static_cast<int>(model.surfaces().size());
  const ScratchFolder folder;
  const fs::path geo = folder.path() / "model.geo", msh = folder.path() / "model.msh",
                 log = folder.path() / "gmsh.log";
  exportIntervals(model, system, solution, "gmsh", geo.string());
  GmshRun run = runGmsh(options, geo, msh, log);
  if (run.exitCode == kAborted || run.exitCode == kSegmentationFault) {
    // Gmsh 4.8 crashes recombining some faces (spheres, faces with a pole): mesh again with only
    // the mapped faces recombined, so the curves and the structured faces are still checked.
    r.gmshShortfalls.push_back("gmsh crashed (" + crashName(run.exitCode) +
                               ") with every face recombined; meshed again recombining only the "
                               "mapped faces");
    std::ofstream(geo, std::ios::app) << "Mesh.RecombineAll = 0;\n";
    const double first = run.seconds;
    run = runGmsh(options, geo, msh, log);
    run.seconds += first;
  }
  r.seconds = run.seconds;
  if (run.exitCode == 124 || run.exitCode == 137)
    r.problems.push_back("gmsh ran past " + run.limit + " s");
  else if (run.exitCode == 127)
    r.problems.push_back("gmsh not found ('" + options.gmsh + "'): install gmsh");
  else if (run.exitCode == kAborted || run.exitCode == kSegmentationFault)
    r.problems.push_back("gmsh crashed (" + crashName(run.exitCode) + ")");
  int perfectMatchFailures = 0;
  bool otherErrors = false;
  for (const std::string& line : run.errors) {
    if (line.find("Perfect Match failed") != std::string::npos) {
      ++perfectMatchFailures;  // the face keeps triangles, reported with its boundary below
    } else if (line.find("-----") == std::string::npos &&
               line.find("error summary") == std::string::npos &&
               line.find(" warnings") == std::string::npos &&
               line.find(" errors") == std::string::npos &&
               line.find("Check the full log") == std::string::npos) {
      r.problems.push_back("gmsh: " + line);
      otherErrors = true;
    }
  }
  if (perfectMatchFailures > 0)
    r.gmshShortfalls.push_back("gmsh: Blossom's perfect match failed on " +
                               std::to_string(perfectMatchFailures) + " faces");
  if (run.exitCode != 0 && run.exitCode != 124 && run.exitCode != 137 && run.exitCode != 127 &&
      run.exitCode != kAborted && run.exitCode != kSegmentationFault &&
      (otherErrors || perfectMatchFailures == 0))
    r.problems.push_back("gmsh failed (exit " + std::to_string(run.exitCode) + ")");
  if (!fs::exists(msh)) return r;

  const GmshMesh mesh = readMsh(msh);
  const double tol = 1e-4 * std::max(1e-3, model.boundingBox().diagonal());
  const std::map<int, Id> curveOf = matchCurves(model, mesh, tol);
  // The curves' counts as Gmsh's 1D mesh has them: what the export told it. Gmsh's 2D meshing
  // sometimes changes them (it split the curves of faces its recombination failed on); that is
  // its doing, reported apart below.
  GmshMesh lines;
  {
    const fs::path lineMsh = folder.path() / "lines.msh";
    const GmshRun oneD = runGmsh(options, geo, lineMsh, folder.path() / "lines.log", 1);
    r.seconds += oneD.seconds;
    lines = fs::exists(lineMsh) ? readMsh(lineMsh) : mesh;
  }
  const std::map<int, Id> lineCurveOf = matchCurves(model, lines, tol);
  std::map<Id, int> tagOfCurve, lineTagOfCurve;
  for (const auto& [tag, curve] : curveOf) tagOfCurve[curve] = tag;
  for (const auto& [tag, curve] : lineCurveOf) lineTagOfCurve[curve] = tag;
  for (const auto& [tag, e] : lines.curves)
    // A degenerate edge (a point: no length, no nodes) is no curve of ours (model_builder
    // excludes it) and carries no intervals.
    if (!lineCurveOf.count(tag) && !(e.box.diagonal() < tol && e.nodes.empty()))
      r.problems.push_back("Gmsh curve " + std::to_string(tag) + " is none of our curves");
  for (const Curve& c : model.curves()) {
    const auto it = lineTagOfCurve.find(c.id);
    if (it == lineTagOfCurve.end()) {
      r.problems.push_back("curve " + std::to_string(c.id) + ": no Gmsh curve at its geometry");
      continue;
    }
    const long got = static_cast<long>(lines.curves.at(it->second).nodes.size()) + 1;
    const long want = intervalOf(x, c.id);
    if (got != want) {
      r.problems.push_back("curve " + std::to_string(c.id) + ": " + std::to_string(got) +
                           " intervals in Gmsh, " + std::to_string(want) + " assigned");
      continue;
    }
    ++r.curvesAgreeing;
    const auto inFaces = tagOfCurve.find(c.id);
    const long inFaceMesh =
        inFaces == tagOfCurve.end()
            ? want
            : static_cast<long>(mesh.curves.at(inFaces->second).nodes.size()) + 1;
    if (inFaceMesh != want)
      r.gmshShortfalls.push_back("curve " + std::to_string(c.id) +
                                 ": Gmsh's face meshing changed its " + std::to_string(want) +
                                 " intervals to " + std::to_string(inFaceMesh));
  }

  std::map<Id, GmshMesh::Entity> faces = facesByOurSurface(model, mesh, curveOf, &r.problems);
  const auto boundaryOf = [&](Id surface) {
    long boundary = 0;
    for (Id loopId : model.surface(surface).loops)
      for (const CurveUse& u : model.loop(loopId).uses) boundary += intervalOf(x, u.curve);
    return boundary;
  };
  // Blossom recombination of one triangulation can strand triangles on a face an all-quad mesh
  // of which exists (an even boundary); another triangulation often recombines whole. Faces left
  // so are meshed again with Gmsh's other triangulators, and each keeps its best mesh.
  const auto stranded = [&](Id surface) {
    const auto it = faces.find(surface);
    return it != faces.end() && (it->second.triangles != 0 || it->second.others != 0) &&
           boundaryOf(surface) % 2 == 0;
  };
  for (const int algorithm : {1, 5}) {
    if (std::none_of(system.surfaces.begin(), system.surfaces.end(),
                     [&](const SurfaceAnalysis& a) { return stranded(a.surface); }))
      break;
    std::ofstream(geo, std::ios::app) << "Mesh.Algorithm = " << algorithm << ";\n";
    const GmshRun again = runGmsh(options, geo, msh, log);
    r.seconds += again.seconds;
    if (!fs::exists(msh)) continue;
    const GmshMesh other = readMsh(msh);
    const std::map<Id, GmshMesh::Entity> otherFaces =
        facesByOurSurface(model, other, matchCurves(model, other, tol), nullptr);
    for (const auto& [surface, e] : otherFaces)
      if (stranded(surface) && e.quads > 0 && e.triangles == 0 && e.others == 0) faces[surface] = e;
  }
  for (const auto& [surface, e] : faces) {
    r.quads += e.quads;
    r.triangles += e.triangles;
    r.otherElements += e.others;
  }
  for (const SurfaceAnalysis& a : system.surfaces) {
    const std::string name = "surface " + std::to_string(a.surface);
    const auto it = faces.find(a.surface);
    if (it == faces.end()) {
      r.problems.push_back(name + ": no Gmsh surface bounded by its curves");
      continue;
    }
    const GmshMesh::Entity& e = it->second;
    if (e.quads == 0 && e.triangles == 0 && e.others == 0) {
      // Gmsh gave up on the face ("consists of no elements"): its failure, the counts hold.
      r.gmshShortfalls.push_back(name + " (" + schemeName(a.scheme) + "): Gmsh made no elements");
      continue;
    }
    if (e.triangles != 0 || e.others != 0) {
      // Every quad has 4 edges and every interior edge 2 quads, so 4 Q = 2 E + B: an odd boundary
      // B has no all-quad mesh; an even one does, and the triangles are Gmsh's recombination's.
      const long boundary = boundaryOf(a.surface);
      (boundary % 2 ? r.problems : r.gmshShortfalls)
          .push_back(name + " (" + schemeName(a.scheme) + "): " + std::to_string(e.triangles) +
                     " triangles and " + std::to_string(e.others) + " other elements among " +
                     std::to_string(e.quads) + " quads (boundary " + std::to_string(boundary) +
                     " intervals, " +
                     (boundary % 2 ? "odd: no all-quad mesh exists)"
                                   : "even: an all-quad mesh exists; Gmsh's recombination left "
                                     "them)"));
      continue;
    }
    ++r.facesAllQuads;
    if (const auto want = structuredQuads(model, a, x)) {
      ++r.structuredFaces;
      if (e.quads != *want)
        r.problems.push_back(name + " (map): " + std::to_string(e.quads) + " quads, not the " +
                             std::to_string(*want) + " of a structured mesh");
    }
  }
  return r;
}

std::string gmshCheckSummary(const GmshCheckResult& r) {
  std::ostringstream s;
  s.precision(3);
  s << r.curvesAgreeing << " of " << r.curves << " curves agree; " << r.facesAllQuads << " of "
    << r.faces << " faces all quads (" << r.structuredFaces << " structured checked); "
    << withCommas(r.quads) << " quads, " << withCommas(r.triangles) << " triangles";
  if (r.otherElements) s << ", " << withCommas(r.otherElements) << " other elements";
  s << "; gmsh " << r.seconds << " s";
  return s.str();
}

}  // namespace iastudio
