// Display triangles of planar faces: meshed without BRepMesh's healer, and meshed again with it
// where the triangles do not cover the face (engine/src/geometry/display_mesh.h).

#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include "geometry/display_mesh.h"

using namespace iastudio;

namespace {

/// A 10 x 10 square with a hole of radius 2: area 100 - 4 pi.
TopoDS_Face squareWithHole() {
  BRepBuilderAPI_MakeFace face(gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), -5, 5, -5, 5);
  const gp_Circ circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1)), 2);
  face.Add(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(circle)).Wire());
  return face.Face();
}

IMeshTools_Parameters planarParameters() {
  IMeshTools_Parameters p;
  p.Deflection = 0.01;
  p.Angle = 0.3;
  p.InternalVerticesMode = false;
  p.MeshAlgo = IMeshTools_MeshAlgoType_Delabella;
  p.ControlSurfaceDeflection = false;
  return p;
}

double exactArea(const TopoDS_Face& face) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  return props.Mass();
}

}  // namespace

TEST(DisplayMesh, APlanarFaceWhoseTrianglesCoverItIsNotMeshedAgain) {
  const TopoDS_Face face = squareWithHole();
  const double area = exactArea(face);
  EXPECT_NEAR(area, 100 - 4 * M_PI, 1e-6);
  // The hole's boundary is 4 pi long; each segment sags at most 0.01 from the circle.
  const ExpectedArea expected{area, 2 * (40 + 4 * M_PI) * 0.01};
  EXPECT_EQ(meshPlanarFaces({face}, {expected}, planarParameters()), 0u);
  EXPECT_NEAR(triangulatedArea(face), area, expected.tolerance);
}

TEST(DisplayMesh, APlanarFaceWhoseTrianglesMissItsAreaIsMeshedAgainWithTheHealer) {
  const TopoDS_Face good = squareWithHole(), suspect = squareWithHole();
  const double area = exactArea(good);
  const ExpectedArea right{area, 0.5}, wrong{2 * area, 0.5};
  EXPECT_EQ(meshPlanarFaces({good, suspect}, {right, wrong}, planarParameters()), 1u);
  // Meshed again, it is still whole (its triangles cover the face as before).
  EXPECT_NEAR(triangulatedArea(suspect), area, 0.5);
  EXPECT_NEAR(triangulatedArea(good), area, 0.5);
  BRepTools::Clean(good);
  EXPECT_EQ(triangulatedArea(good), -1);  // no triangulation: -1, never a silent 0
}
