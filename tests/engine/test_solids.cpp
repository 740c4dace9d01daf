#include "test_solids.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>

#include <atomic>
#include <filesystem>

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

Model extrudedProfile(const Polygon& outer, const std::vector<Polygon>& holes, double height) {
  BRepBuilderAPI_MakeFace face(gp_Pln(gp::Origin(), gp::DZ()), polygonWire(outer), true);
  for (const Polygon& hole : holes) {
    Polygon clockwise(hole.rbegin(), hole.rend());
    face.Add(polygonWire(clockwise));
  }
  const TopoDS_Shape solid = BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, height)).Shape();
  static std::atomic<int> counter{0};
  const auto path =
      std::filesystem::temp_directory_path() /
      ("iastudio-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".brep");
  EXPECT_TRUE(BRepTools::Write(solid, path.c_str()));
  Model model = importModel(path.string());
  std::filesystem::remove(path);
  return model;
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
