#include "support/test_solids.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/model_io.h"

namespace iastudio::test {

namespace {
TopoDS_Wire polygonWire(const Polygon& points) {
  BRepBuilderAPI_MakePolygon polygon;
  for (const auto& [x, y] : points) polygon.Add(gp_Pnt(x, y, 0));
  polygon.Close();
  return polygon.Wire();
}
}  // namespace

namespace {
TopoDS_Shape prism(const Polygon& outer, const std::vector<Polygon>& holes, double height) {
  BRepBuilderAPI_MakeFace face(gp_Pln(gp::Origin(), gp::DZ()), polygonWire(outer), true);
  for (const Polygon& hole : holes) {
    Polygon clockwise(hole.rbegin(), hole.rend());
    face.Add(polygonWire(clockwise));
  }
  return BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, height)).Shape();
}

Model importShape(const TopoDS_Shape& solid) {
  static std::atomic<int> counter{0};
  const auto path =
      std::filesystem::temp_directory_path() /
      ("iastudio-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".brep");
  EXPECT_TRUE(BRepTools::Write(solid, path.c_str()));
  Model model = importModel(path.string());
  std::filesystem::remove(path);
  return model;
}
}  // namespace

Model extrudedProfile(const Polygon& outer, const std::vector<Polygon>& holes, double height) {
  return importShape(prism(outer, holes, height));
}

namespace {
/// A star-shaped outline: 4 to 7 corners at jittered angles (gaps under 135 degrees), radii
/// 3..5, so a disk of radius 1.1 around the origin stays inside for holes.
Polygon starOutline(std::mt19937& rng) {
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  const int n = std::uniform_int_distribution<int>(4, 7)(rng);
  Polygon outer;
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * (k + uniform(-0.25, 0.25)) / n;
    const double r = uniform(3, 5);
    outer.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
  return outer;
}
}  // namespace

RandomSweepSolid randomSweepSolid(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  RandomSweepSolid result;
  const Polygon outer = starOutline(rng);
  // Through holes: small squares or triangles on the x axis slots.
  std::vector<Polygon> holes;
  for (double slot : {-0.65, 0.65}) {
    if (integer(0, 2) == 0) continue;
    const double size = uniform(0.2, 0.3), turn = uniform(0, M_PI);
    const int corners = integer(0, 1) ? 4 : 3;
    Polygon hole;
    for (int k = 0; k < corners; ++k)
      hole.push_back({slot + size * std::cos(turn + 2 * M_PI * k / corners),
                      size * std::sin(turn + 2 * M_PI * k / corners)});
    holes.push_back(hole);
  }
  result.throughHoles = static_cast<int>(holes.size());
  result.height = integer(4, 8);
  TopoDS_Shape solid = prism(outer, holes, result.height);
  // Blind holes on the y axis slots, from the top, the bottom or both (coaxial ones leave a
  // layer between them).
  for (double slot : {-0.65, 0.65}) {
    const int kind = integer(0, 3);  // 0 none, 1 top, 2 bottom, 3 both
    const double radius = uniform(0.2, 0.3);
    int topDepth = 0;
    if (kind == 1 || kind == 3) {
      topDepth = integer(1, result.height - (kind == 3 ? 2 : 1));
      result.blind.push_back({0, slot, radius, true, topDepth});
    }
    if (kind == 2 || kind == 3) {
      const int depth = integer(1, result.height - 1 - topDepth);
      result.blind.push_back(
          {0, slot, radius * (kind == 3 ? uniform(0.7, 1.0) : 1.0), false, depth});
    }
  }
  for (const BlindHole& b : result.blind) {
    const double z0 = b.fromTop ? result.height - b.depth : -1;
    const double z1 = b.fromTop ? result.height + 1 : b.depth;
    const TopoDS_Shape tool =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, z0), gp::DZ()), b.radius, z1 - z0).Shape();
    BRepAlgoAPI_Cut cut(solid, tool);
    EXPECT_TRUE(cut.IsDone());
    solid = cut.Shape();
  }
  result.model = importShape(solid);
  return result;
}

namespace {

/// The outline of a feature solid and the points (slots) that keep at least 1.1 from it, at
/// least 2 apart (star: 1.1 from the outline, 0.9 apart), for holes and bosses.
struct Profile {
  std::string kind;
  Polygon outer;
  std::vector<std::pair<double, double>> slots;
  double slotRadius = 0.4;  ///< the largest hole or boss radius a slot takes
};

Profile randomProfile(std::mt19937& rng) {
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  Profile p;
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0: {
      p.kind = "star";
      p.outer = starOutline(rng);
      p.slots = {{0.65, 0}, {-0.65, 0}, {0, 0.65}, {0, -0.65}};
      p.slotRadius = 0.3;
      break;
    }
    case 1: {
      p.kind = "L";
      const double a = uniform(6, 9), b = uniform(6, 9), t = uniform(2.6, 3.4),
                   slant = uniform(0, 1);
      p.outer = {{0, 0}, {a, 0}, {a - slant, t}, {t, t}, {t, b}, {0, b}};
      p.slots = {{t / 2, t / 2}, {a - 1.9, t / 2}, {t / 2, b - 1.4}};
      break;
    }
    case 2: {
      p.kind = "U";
      const double w = uniform(8, 10), h = uniform(6, 8), t = uniform(2.6, 3.2);
      p.outer = {{0, 0}, {w, 0}, {w, h}, {w - t, h}, {w - t, t}, {t, t}, {t, h}, {0, h}};
      p.slots = {{t / 2, h - 1.4}, {w / 2, t / 2}, {w - t / 2, h - 1.4}, {t / 2, t / 2}};
      break;
    }
    default: {
      p.kind = "T";
      const double s = uniform(2.6, 3.2), w = uniform(8, 10), t = uniform(2.6, 3.2),
                   h = uniform(6.5, 8);
      p.outer = {{-s / 2, 0}, {s / 2, 0},  {s / 2, h - t},  {w / 2, h - t},
                 {w / 2, h},  {-w / 2, h}, {-w / 2, h - t}, {-s / 2, h - t}};
      p.slots = {{0, 1.4}, {0, h - t / 2}, {-w / 2 + 1.4, h - t / 2}, {w / 2 - 1.4, h - t / 2}};
      break;
    }
  }
  return p;
}

/// A z-axis cylinder whose seam faces a random direction.
TopoDS_Shape cylinder(double x, double y, double z0, double z1, double radius, std::mt19937& rng) {
  const double seam = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
  const gp_Ax2 axis(gp_Pnt(x, y, z0), gp::DZ(), gp_Dir(std::cos(seam), std::sin(seam), 0));
  return BRepPrimAPI_MakeCylinder(axis, radius, z1 - z0).Shape();
}

/// Rounds the vertical edges standing on the chosen outline corners; the shape as it was when
/// the kernel cannot.
TopoDS_Shape roundCorners(const TopoDS_Shape& solid, const Polygon& corners, double radius,
                          int& rounded) {
  if (corners.empty()) return solid;
  try {
    BRepFilletAPI_MakeFillet fillet(solid);
    int added = 0;
    for (TopExp_Explorer e(solid, TopAbs_EDGE); e.More(); e.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
      const BRepAdaptor_Curve curve(edge);
      if (curve.GetType() != GeomAbs_Line || std::abs(curve.Line().Direction().Z()) < 0.999)
        continue;
      const gp_Pnt p = curve.Value(curve.FirstParameter());
      for (const auto& [x, y] : corners)
        if (std::hypot(p.X() - x, p.Y() - y) < 1e-6) {
          fillet.Add(radius, edge);
          ++added;
        }
    }
    fillet.Build();
    if (!fillet.IsDone()) return solid;
    rounded += added;
    return fillet.Shape();
  } catch (const Standard_Failure&) {
    return solid;
  }
}

}  // namespace

FeatureSolid randomFeatureSolid(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  FeatureSolid result;
  const Profile profile = randomProfile(rng);
  result.profile = profile.kind;
  result.height = integer(4, 8);
  const int h = result.height;
  TopoDS_Shape solid = prism(profile.outer, {}, h);
  // Rounded vertical edges: each corner with probability 0.3 (a star's edges are long enough
  // for radius 0.3, the others' for up to 0.6).
  Polygon corners;
  for (const auto& c : profile.outer)
    if (integer(0, 9) < 3) corners.push_back(c);
  solid = roundCorners(solid, corners, profile.kind == "star" ? 0.3 : uniform(0.3, 0.6),
                       result.roundedEdges);
  for (const auto& [x, y] : profile.slots) {
    const double r = uniform(0.6, 1.0) * profile.slotRadius;
    TopoDS_Shape tool;
    bool cut = true;
    switch (integer(0, 5)) {
      case 0:  // nothing
        continue;
      case 1:  // through: a cylinder or a square prism
        ++result.throughHoles;
        if (integer(0, 1)) {
          tool = cylinder(x, y, -1, h + 1, r, rng);
        } else {
          const double turn = uniform(0, M_PI);
          Polygon square;
          for (int k = 0; k < 4; ++k)
            square.push_back(
                {x + r * std::cos(turn + M_PI * k / 2), y + r * std::sin(turn + M_PI * k / 2)});
          tool = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(gp_Pln(gp::Origin(), gp::DZ()),
                                                               polygonWire(square), true)
                                           .Face(),
                                       gp_Vec(0, 0, h + 2))
                     .Shape();
          gp_Trsf down;
          down.SetTranslation(gp_Vec(0, 0, -1));
          tool = BRepBuilderAPI_Transform(tool, down, true).Shape();
        }
        break;
      case 2:  // blind from the top
        ++result.blindTop;
        tool = cylinder(x, y, h - integer(1, h - 1), h + 1, r, rng);
        break;
      case 3:  // blind from the bottom
        ++result.blindBottom;
        tool = cylinder(x, y, -1, integer(1, h - 1), r, rng);
        break;
      case 4: {  // coaxial blind holes from both sides, a layer or more between them
        ++result.coaxialPairs;
        const int top = integer(1, h - 2), bottom = integer(1, h - 1 - top);
        solid = BRepAlgoAPI_Cut(solid, cylinder(x, y, h - top, h + 1, r, rng)).Shape();
        tool = cylinder(x, y, -1, bottom, r * uniform(0.7, 1.0), rng);
        break;
      }
      default:  // a boss on top
        ++result.bosses;
        tool = cylinder(x, y, h - 0.5, h + integer(1, 3), r, rng);
        cut = false;
        break;
    }
    solid = cut ? BRepAlgoAPI_Cut(solid, tool).Shape() : BRepAlgoAPI_Fuse(solid, tool).Shape();
  }
  gp_Trsf turn;
  turn.SetRotation(gp::OZ(), uniform(0, 2 * M_PI));
  solid = BRepBuilderAPI_Transform(solid, turn, true).Shape();
  result.model = importShape(solid);
  return result;
}

std::string buildFailure(const Model& model, const Settings& settings) {
  try {
    (void)buildConstraintSystem(model, settings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Id curveAt(const Model& model, Vec3 p) {
  for (const Curve& c : model.curves())
    if (norm(c.midpoint - p) < 1e-6) return c.id;
  ADD_FAILURE() << "no curve with midpoint (" << p.x << ", " << p.y << ", " << p.z << ")";
  return 0;
}

Id surfaceAt(const Model& model, Vec3 p) {
  for (const Surface& s : model.surfaces())
    if (norm(s.centroid - p) < 1e-6) return s.id;
  ADD_FAILURE() << "no surface with centroid (" << p.x << ", " << p.y << ", " << p.z << ")";
  return 0;
}

}  // namespace iastudio::test
