// Display triangles of a model's surfaces, made on first use (topology.h, Model::displayMesh).

#include <BRepAdaptor_Surface.hxx>
#include <BRepMesh_Context.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS_Compound.hxx>
#include <cmath>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "display_mesh.h"
#include "geometry_kernel.h"
#include "geometry_module.h"
#include "iastudio/error.h"

namespace iastudio {

double triangulatedArea(const TopoDS_Face& face) {
  TopLoc_Location location;
  const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, location);
  if (mesh.IsNull()) return -1;
  double area = 0;
  for (int i = 1; i <= mesh->NbTriangles(); ++i) {
    int a = 0, b = 0, c = 0;
    mesh->Triangle(i).Get(a, b, c);
    const gp_Vec ab(mesh->Node(a), mesh->Node(b)), ac(mesh->Node(a), mesh->Node(c));
    area += 0.5 * ab.Crossed(ac).Magnitude();
  }
  return area;
}

size_t meshPlanarFaces(const std::vector<TopoDS_Face>& planar,
                       const std::vector<ExpectedArea>& expected,
                       const IMeshTools_Parameters& parameters) {
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  for (const TopoDS_Face& face : planar) builder.Add(all, face);
  Handle(BRepMesh_Context) unhealed = new BRepMesh_Context(parameters.MeshAlgo);
  unhealed->SetModelHealer(Handle(IMeshTools_ModelAlgo)());
  BRepMesh_IncrementalMesh mesher;
  mesher.SetShape(all);
  mesher.ChangeParameters() = parameters;
  mesher.Perform(unhealed);
  TopoDS_Compound retry;
  builder.MakeCompound(retry);
  size_t healed = 0;
  for (size_t i = 0; i < planar.size(); ++i) {
    const double area = triangulatedArea(planar[i]);
    if (area >= 0 && std::abs(area - expected[i].area) <= expected[i].tolerance) continue;
    BRepTools::Clean(planar[i]);
    builder.Add(retry, planar[i]);
    ++healed;
  }
  if (healed) BRepMesh_IncrementalMesh withHealer(retry, parameters);
  return healed;
}

namespace {

/// Models of more than this many faces are drawn with half the angular resolution: software
/// rendering pays per triangle (plate-holes-3000, 3,006 faces: 516,012 triangles drew in 0.35 s
/// a frame on llvmpipe, 264,012 in 0.23 s; BRepMesh took 6.5 s instead of 3.1 s and 120 MB
/// more). A full circle then has 21 segments instead of 42; the curves keep their own finer
/// polylines, so edges still read round.
constexpr size_t kFineDisplayFaces = 1000;

/// Planar faces get no interior nodes (flat shading needs none, and without them BRepMesh's
/// Delaunay is not quadratic in the number of holes); curved faces keep them for smooth shading.
/// Faces are meshed in parallel: each face's triangles depend only on that face and its edges.
void meshFaces(const std::vector<TopoDS_Face>& faces, const std::vector<ExpectedArea>& expected,
               double deflection) {
  BRep_Builder builder;
  TopoDS_Compound curved;
  builder.MakeCompound(curved);
  std::vector<TopoDS_Face> planar;
  std::vector<ExpectedArea> planarExpected;
  for (size_t f = 0; f < faces.size(); ++f) {
    if (BRepAdaptor_Surface(faces[f], false).GetType() == GeomAbs_Plane) {
      planar.push_back(faces[f]);
      planarExpected.push_back(expected[f]);
    } else {
      builder.Add(curved, faces[f]);
    }
  }
  IMeshTools_Parameters parameters;
  parameters.Deflection = deflection;
  parameters.Angle = faces.size() > kFineDisplayFaces ? 0.6 : 0.3;
  parameters.InParallel = true;
  BRepMesh_IncrementalMesh curvedMesh(curved, parameters);
  parameters.InternalVerticesMode = false;
  parameters.MeshAlgo = IMeshTools_MeshAlgoType_Delabella;
  parameters.ControlSurfaceDeflection = false;
  (void)meshPlanarFaces(planar, planarExpected, parameters);
}

TriangleMesh faceTriangles(const TopoDS_Face& face, const Handle(Poly_Triangulation) & mesh,
                           const TopLoc_Location& location) {
  TriangleMesh result;
  const gp_Trsf transform = location.Transformation();
  for (int i = 1; i <= mesh->NbNodes(); ++i) {
    const gp_Pnt p = mesh->Node(i).Transformed(transform);
    result.points.push_back({p.X(), p.Y(), p.Z()});
  }
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  for (int i = 1; i <= mesh->NbTriangles(); ++i) {
    int a = 0, b = 0, c = 0;
    mesh->Triangle(i).Get(a, b, c);
    if (reversed) std::swap(b, c);
    result.triangles.push_back({a - 1, b - 1, c - 1});
  }
  return result;
}

void makeDisplay(const GeometryKernel& kernel, const std::vector<ExpectedArea>& expected) {
  GeometryKernel::Display& display = kernel.display;
  display.meshes.assign(kernel.faces.size(), {});
  try {
    meshFaces(kernel.faces, expected, kernel.displayDeflection);
  } catch (const Standard_Failure& failure) {
    display.notes.push_back(std::string("the display triangulation failed (") +
                            failure.GetMessageString() + "): surfaces without it are not drawn");
  }
  for (size_t f = 0; f < kernel.faces.size(); ++f) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(kernel.faces[f], location);
    if (mesh.IsNull()) {
      display.notes.push_back(displayName(EntityKind::Surface, static_cast<Id>(f + 1)) +
                              ": no display triangulation (it will not be drawn shaded)");
      continue;
    }
    display.meshes[f] = faceTriangles(kernel.faces[f], mesh, location);
  }
  // The copies are all the views use. Dropping OpenCASCADE's own triangulations keeps every
  // later geometric query (bounding boxes use triangles when a face has them) the same as in a
  // model never drawn, and gives back their memory; BRepMesh's transient structures, spread
  // over its worker threads' heaps, are handed back to the system as well.
  for (const TopoDS_Face& face : kernel.faces) BRepTools::Clean(face);
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

const GeometryKernel::Display& madeDisplay(const Model& model) {
  static const GeometryKernel::Display none;
  const GeometryKernel* kernel = model.kernel();
  if (!kernel) return none;
  std::call_once(kernel->display.made, [&model, kernel] {
    std::vector<ExpectedArea> expected;
    for (const Surface& s : model.surfaces()) {
      double boundary = 0;
      for (Id loop : s.loops)
        for (const CurveUse& use : model.loop(loop).uses) boundary += model.curve(use.curve).length;
      expected.push_back({s.area, 2 * boundary * kernel->displayDeflection + 1e-6 * s.area});
    }
    makeDisplay(*kernel, expected);
  });
  return kernel->display;
}

}  // namespace

namespace occt {

const TriangleMesh& displayMesh(const Model& model, Id surfaceId) {
  static const TriangleMesh empty;
  const Surface& s = model.surface(surfaceId);
  const GeometryKernel::Display& display = madeDisplay(model);
  const size_t index = static_cast<size_t>(s.id - 1);
  return index < display.meshes.size() ? display.meshes[index] : empty;
}

void prepareDisplay(const Model& model) { (void)madeDisplay(model); }

const std::vector<std::string>& displayNotes(const Model& model) {
  return madeDisplay(model).notes;
}

}  // namespace occt

}  // namespace iastudio
