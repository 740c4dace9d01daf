#include "support/test_solids.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <TopoDS.hxx>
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

RandomSweepSolid randomSweepSolid(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  RandomSweepSolid result;
  // Star-shaped outline: jittered angles (gaps under 135 degrees), radii 3..5, so a disk of
  // radius 1.1 around the origin stays inside for the holes.
  const int n = integer(4, 7);
  Polygon outer;
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * (k + uniform(-0.25, 0.25)) / n;
    const double r = uniform(3, 5);
    outer.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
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
