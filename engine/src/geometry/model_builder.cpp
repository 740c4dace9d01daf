// Turns an OpenCASCADE shape into the engine's topology model (see topology.h for the id and
// orientation conventions this file implements).

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepClass3d.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLib_IsPlanarSurface.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

#include "geometry/geometry_kernel.h"
#include "geometry/geometry_module.h"
#include "iastudio/error.h"

namespace iastudio {

namespace {

Vec3 toVec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 toVec(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

/// The tight box of the shape's geometry (not its tolerance-inflated one): the exports find our
/// curves and surfaces in other tools by it.
BoundingBox exactBox(const TopoDS_Shape& shape) {
  Bnd_Box exact;
  BRepBndLib::AddOptimal(shape, exact, false, false);
  double x0, y0, z0, x1, y1, z1;
  exact.Get(x0, y0, z0, x1, y1, z1);
  BoundingBox box;
  box.add({x0, y0, z0});
  box.add({x1, y1, z1});
  return box;
}

std::string curveGeometryName(GeomAbs_CurveType type) {
  switch (type) {
    case GeomAbs_Line:
      return "line";
    case GeomAbs_Circle:
      return "circle";
    case GeomAbs_Ellipse:
      return "ellipse";
    case GeomAbs_Hyperbola:
      return "hyperbola";
    case GeomAbs_Parabola:
      return "parabola";
    case GeomAbs_BezierCurve:
      return "bezier";
    case GeomAbs_BSplineCurve:
      return "bspline";
    case GeomAbs_OffsetCurve:
      return "offset";
    default:
      return "other";
  }
}

std::string surfaceGeometryName(GeomAbs_SurfaceType type) {
  switch (type) {
    case GeomAbs_Plane:
      return "plane";
    case GeomAbs_Cylinder:
      return "cylinder";
    case GeomAbs_Cone:
      return "cone";
    case GeomAbs_Sphere:
      return "sphere";
    case GeomAbs_Torus:
      return "torus";
    case GeomAbs_BezierSurface:
      return "bezier";
    case GeomAbs_BSplineSurface:
      return "bspline";
    case GeomAbs_SurfaceOfRevolution:
      return "revolution";
    case GeomAbs_SurfaceOfExtrusion:
      return "extrusion";
    case GeomAbs_OffsetSurface:
      return "offset";
    default:
      return "other";
  }
}

std::string formatPoint(Vec3 p) {
  std::ostringstream s;
  s.precision(6);
  auto clean = [](double v) { return std::abs(v) < 1e-9 ? 0.0 : v; };  // no -2.2e-16 in messages
  s << "(" << clean(p.x) << ", " << clean(p.y) << ", " << clean(p.z) << ")";
  return s.str();
}

/// Outward normal of a face at the point closest to p; the zero vector where undefined.
Vec3 faceNormalAt(const TopoDS_Face& face, Vec3 p) {
  // No restriction: with it the adaptor walks every edge of the face for its UV bounds, which
  // makes a normal on a plate with 1000 holes cost thousands of edge lookups.
  BRepAdaptor_Surface adaptor(face, false);
  GeomAPI_ProjectPointOnSurf projection(gp_Pnt(p.x, p.y, p.z), BRep_Tool::Surface(face));
  if (projection.NbPoints() == 0) return {};
  double u = 0, v = 0;
  projection.LowerDistanceParameters(u, v);
  BRepLProp_SLProps props(adaptor, u, v, 1, 1e-9);
  if (!props.IsNormalDefined()) return {};
  gp_Dir n = props.Normal();
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return {n.X(), n.Y(), n.Z()};
}

/// Deterministic builder state: maps fill in the order that defines the ids.
struct Builder {
  Model* model;
  GeometryKernel* kernel;
  std::vector<Volume>& volumes;
  std::vector<Shell>& shells;
  std::vector<Surface>& surfaces;
  std::vector<Loop>& loops;
  std::vector<Curve>& curves;
  std::vector<Vertex>& vertices;
  std::vector<std::string>& notes;

  TopTools_IndexedMapOfShape faceMap, edgeMap, vertexMap;

  void collectVolumes() {
    TopTools_IndexedMapOfShape solidMap;
    TopExp::MapShapes(kernel->shape, TopAbs_SOLID, solidMap);
    if (solidMap.Extent() == 0) throw GeometryError("the shape holds no solid");
    for (int s = 1; s <= solidMap.Extent(); ++s) {
      const TopoDS_Solid solid = TopoDS::Solid(solidMap(s));
      kernel->solids.push_back(solid);
      Volume volume;
      volume.id = s;
      TopoDS_Shell outer = BRepClass3d::OuterShell(solid);
      std::vector<TopoDS_Shell> solidShells;
      if (!outer.IsNull()) solidShells.push_back(outer);
      for (TopoDS_Iterator it(solid); it.More(); it.Next()) {
        if (it.Value().ShapeType() != TopAbs_SHELL) continue;
        if (!outer.IsNull() && it.Value().IsSame(outer)) continue;
        solidShells.push_back(TopoDS::Shell(it.Value()));
      }
      for (size_t k = 0; k < solidShells.size(); ++k) {
        Shell shell;
        shell.id = static_cast<Id>(shells.size()) + 1;
        shell.volume = volume.id;
        shell.outer = (k == 0 && !outer.IsNull());
        // Compose with the solid's orientation so faces carry their orientation in this volume.
        const TopoDS_Shape orientedShell = solidShells[k].Oriented(
            TopAbs::Compose(solid.Orientation(), solidShells[k].Orientation()));
        for (TopExp_Explorer fx(orientedShell, TopAbs_FACE); fx.More(); fx.Next()) {
          int index = faceMap.FindIndex(fx.Current());
          if (index == 0) {
            index = faceMap.Add(fx.Current());
            Surface surface;
            surface.id = index;
            surface.volume = volume.id;
            surface.volumes = {volume.id};
            surfaces.push_back(surface);
            kernel->faces.push_back(TopoDS::Face(fx.Current()));
          } else {
            addOwner(index, volume.id, fx.Current());
          }
          if (std::find(shell.surfaces.begin(), shell.surfaces.end(), index) ==
              shell.surfaces.end())
            shell.surfaces.push_back(index);
          volume.surfaces.push_back(index);
        }
        volume.shells.push_back(shell.id);
        shells.push_back(shell);
      }
      std::sort(volume.surfaces.begin(), volume.surfaces.end());
      volume.surfaces.erase(std::unique(volume.surfaces.begin(), volume.surfaces.end()),
                            volume.surfaces.end());
      volumes.push_back(volume);
    }
  }

  /// A face already met in an earlier volume: merged between the two (merge.h). Only two
  /// volumes can meet at a face, from opposite sides; anything else no hex mesh can follow, and
  /// the file (or the merge) is refused as bad input.
  void addOwner(int index, Id volume, const TopoDS_Shape& face) {
    Surface& surface = surfaces[static_cast<size_t>(index - 1)];
    if (surface.volumes.back() == volume) return;  // a face used twice by one volume's shells
    const std::string name = displayName(EntityKind::Surface, surface.id);
    if (surface.volumes.size() >= 2)
      throw InputError(model->source() + ": " + name + " is shared by volumes " +
                       std::to_string(surface.volumes[0]) + ", " +
                       std::to_string(surface.volumes[1]) + " and " + std::to_string(volume) +
                       ": non-manifold (at most two volumes can meet at a surface)");
    if (face.Orientation() == kernel->faces[static_cast<size_t>(index - 1)].Orientation())
      throw InputError(model->source() + ": " + name + " is shared by volumes " +
                       std::to_string(surface.volumes[0]) + " and " + std::to_string(volume) +
                       " from the same side: the volumes overlap there");
    surface.volumes.push_back(volume);
  }

  Id curveIdOf(const TopoDS_Edge& edge) {
    int index = edgeMap.FindIndex(edge);
    if (index == 0) {
      index = edgeMap.Add(edge);
      kernel->edges.push_back(TopoDS::Edge(edge.Oriented(TopAbs_FORWARD)));
    }
    return index;
  }

  /// Lexicographic order of points with a tolerance, so that ties survive round-off.
  bool lessPoint(Vec3 a, Vec3 b) const {
    const double tol = 1e-7 * std::max(1.0, model->boundingBox().diagonal());
    for (auto [u, v] : {std::pair{a.x, b.x}, std::pair{a.y, b.y}, std::pair{a.z, b.z}})
      if (std::abs(u - v) > tol) return u < v;
    return false;
  }

  /// A use before its curve has an id: the oriented edge plus its sort key.
  struct PendingUse {
    TopoDS_Edge edge;
    int sense;
    Vec3 start, mid;
  };

  bool lessUse(const PendingUse& a, const PendingUse& b) const {
    if (lessPoint(a.start, b.start)) return true;
    if (lessPoint(b.start, a.start)) return false;
    return lessPoint(a.mid, b.mid);
  }

  /// Walks each wire, then makes the result independent of where the kernel started each wire
  /// and in which order it lists the inner wires (both change when a STEP file is rewritten):
  /// a loop starts at its use with the smallest start point (then curve midpoint), and inner
  /// loops are ordered by that first use.
  void collectLoops() {
    for (size_t f = 0; f < kernel->faces.size(); ++f) {
      const TopoDS_Face& face = kernel->faces[f];
      Surface& surface = surfaces[f];
      const TopoDS_Wire outer = BRepTools::OuterWire(face);
      std::vector<TopoDS_Wire> wires;
      if (!outer.IsNull()) wires.push_back(outer);
      for (TopExp_Explorer wx(face, TopAbs_WIRE); wx.More(); wx.Next()) {
        if (!outer.IsNull() && wx.Current().IsSame(outer)) continue;
        wires.push_back(TopoDS::Wire(wx.Current()));
      }
      std::vector<std::vector<PendingUse>> pending;
      for (const TopoDS_Wire& wire : wires) {
        std::vector<PendingUse> uses;
        for (BRepTools_WireExplorer ex(wire, face); ex.More(); ex.Next()) {
          const TopoDS_Edge& edge = ex.Current();
          if (BRep_Tool::Degenerated(edge)) {
            TopoDS_Vertex v1, v2;
            TopExp::Vertices(edge, v1, v2);
            notes.push_back(displayName(EntityKind::Surface, surface.id) + ": degenerate edge at " +
                            formatPoint(v1.IsNull() ? Vec3{} : toVec(BRep_Tool::Pnt(v1))) +
                            " excluded (it has no length, so no intervals)");
            continue;
          }
          // Current().Orientation() is the composed orientation in the wire; the explorer's own
          // Orientation() is wrong for closed edges (single-edge holes, seams).
          const TopAbs_Orientation o = ex.Current().Orientation();
          if (o != TopAbs_FORWARD && o != TopAbs_REVERSED) {
            notes.push_back(displayName(EntityKind::Surface, surface.id) +
                            ": internal or external edge excluded from its loops");
            continue;
          }
          BRepAdaptor_Curve adaptor(edge);
          const double t = o == TopAbs_FORWARD ? adaptor.FirstParameter() : adaptor.LastParameter();
          const Vec3 mid =
              toVec(adaptor.Value(0.5 * (adaptor.FirstParameter() + adaptor.LastParameter())));
          uses.push_back({edge, o == TopAbs_FORWARD ? 1 : -1, toVec(adaptor.Value(t)), mid});
        }
        if (uses.empty()) continue;  // a wire of degenerate edges only (sphere pole)
        size_t first = 0;
        for (size_t i = 1; i < uses.size(); ++i)
          if (lessUse(uses[i], uses[first])) first = i;
        std::rotate(uses.begin(), uses.begin() + static_cast<long>(first), uses.end());
        pending.push_back(std::move(uses));
      }
      if (pending.size() > 2)
        std::sort(pending.begin() + 1, pending.end(),
                  [this](const auto& a, const auto& b) { return lessUse(a.front(), b.front()); });
      for (size_t w = 0; w < pending.size(); ++w) {
        Loop loop;
        loop.surface = surface.id;
        loop.outer = (w == 0);
        for (const PendingUse& use : pending[w])
          loop.uses.push_back({curveIdOf(use.edge), use.sense});
        loop.id = static_cast<Id>(loops.size()) + 1;
        surface.loops.push_back(loop.id);
        loops.push_back(loop);
      }
    }
  }

  void collectCurvesAndVertices(double deflection) {
    curves.resize(static_cast<size_t>(edgeMap.Extent()));
    std::vector<std::pair<TopoDS_Vertex, TopoDS_Vertex>> ends(curves.size());
    for (size_t c = 0; c < curves.size(); ++c) {
      const TopoDS_Edge& edge = kernel->edges[c];
      Curve& curve = curves[c];
      curve.id = static_cast<Id>(c) + 1;
      TopExp::Vertices(edge, ends[c].first, ends[c].second);
      BRepAdaptor_Curve adaptor(edge);
      const double first = adaptor.FirstParameter();
      const double last = adaptor.LastParameter();
      curve.geometry = curveGeometryName(adaptor.GetType());
      curve.length = GCPnts_AbscissaPoint::Length(adaptor);
      gp_Pnt p;
      gp_Vec d;
      adaptor.D1(first, p, d);
      curve.startPoint = toVec(p);
      curve.startTangent = normalized(toVec(d));
      adaptor.D1(last, p, d);
      curve.endPoint = toVec(p);
      curve.endTangent = normalized(toVec(d));
      GCPnts_AbscissaPoint half(adaptor, curve.length / 2, first);
      curve.midpoint = half.IsDone() ? toVec(adaptor.Value(half.Parameter()))
                                     : toVec(adaptor.Value(0.5 * (first + last)));
      curve.box = exactBox(edge);
      if (adaptor.GetType() == GeomAbs_Line) {
        curve.polyline = {curve.startPoint, curve.endPoint};
      } else {
        GCPnts_TangentialDeflection sampler(adaptor, first, last, 0.12, deflection, 3);
        for (int i = 1; i <= sampler.NbPoints(); ++i)
          curve.polyline.push_back(toVec(sampler.Value(i)));
      }
    }
    for (size_t c = 0; c < curves.size(); ++c) {
      for (const TopoDS_Vertex* v : {&ends[c].first, &ends[c].second}) {
        if (v->IsNull()) continue;
        if (vertexMap.FindIndex(*v) == 0) {
          vertexMap.Add(*v);
          Vertex vertex;
          vertex.id = vertexMap.Extent();
          vertex.point = toVec(BRep_Tool::Pnt(*v));
          vertices.push_back(vertex);
        }
      }
      Curve& curve = curves[c];
      curve.start = ends[c].first.IsNull() ? 0 : vertexMap.FindIndex(ends[c].first);
      curve.end = ends[c].second.IsNull() ? 0 : vertexMap.FindIndex(ends[c].second);
      curve.closed = curve.start != 0 && curve.start == curve.end;
      for (Id v : {curve.start, curve.end}) {
        if (v == 0) continue;
        auto& list = vertices[static_cast<size_t>(v - 1)].curves;
        if (std::find(list.begin(), list.end(), curve.id) == list.end()) list.push_back(curve.id);
      }
    }
    for (auto& vertex : vertices) std::sort(vertex.curves.begin(), vertex.curves.end());
    for (const Loop& loop : loops) {
      for (const CurveUse& use : loop.uses) {
        auto& list = curves[static_cast<size_t>(use.curve - 1)].surfaces;
        if (std::find(list.begin(), list.end(), loop.surface) == list.end())
          list.push_back(loop.surface);
      }
    }
    for (auto& curve : curves) std::sort(curve.surfaces.begin(), curve.surfaces.end());
  }

  /// Start vertex and tangents of uses, then the interior angle at each loop vertex.
  void computeLoopAngles() {
    for (Loop& loop : loops) {
      const TopoDS_Face& face = kernel->faces[static_cast<size_t>(loop.surface - 1)];
      const size_t n = loop.uses.size();
      loop.vertices.resize(n);
      loop.interiorAngles.resize(n);
      for (size_t i = 0; i < n; ++i) {
        const CurveUse& use = loop.uses[i];
        const Curve& curve = curves[static_cast<size_t>(use.curve - 1)];
        loop.vertices[i] = use.sense > 0 ? curve.start : curve.end;
      }
      for (size_t i = 0; i < n; ++i) {
        const CurveUse& in = loop.uses[(i + n - 1) % n];
        const CurveUse& out = loop.uses[i];
        const Curve& cin = curves[static_cast<size_t>(in.curve - 1)];
        const Curve& cout = curves[static_cast<size_t>(out.curve - 1)];
        const Vec3 tin = in.sense > 0 ? cin.endTangent : -cin.startTangent;
        const Vec3 tout = out.sense > 0 ? cout.startTangent : -cout.endTangent;
        const Vec3 at = out.sense > 0 ? cout.startPoint : cout.endPoint;
        const Vec3 normal = faceNormalAt(face, at);
        loop.interiorAngles[i] = M_PI - std::atan2(dot(cross(tin, tout), normal), dot(tin, tout));
      }
    }
  }

  void computeSurfaceFacts() {
    const double planarTolerance = 1e-7 * std::max(1.0, model->boundingBox().diagonal());
    for (size_t f = 0; f < kernel->faces.size(); ++f) {
      const TopoDS_Face& face = kernel->faces[f];
      Surface& surface = surfaces[f];
      BRepAdaptor_Surface adaptor(face);
      surface.geometry = surfaceGeometryName(adaptor.GetType());
      surface.box = exactBox(face);
      GProp_GProps props;
      BRepGProp::SurfaceProperties(face, props);
      surface.area = props.Mass();
      surface.centroid = toVec(props.CentreOfMass());
      if (adaptor.GetType() == GeomAbs_Plane) {
        surface.planar = true;
        gp_Dir n = adaptor.Plane().Axis().Direction();
        if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
        surface.planeNormal = {n.X(), n.Y(), n.Z()};
      } else if (adaptor.GetType() == GeomAbs_BSplineSurface ||
                 adaptor.GetType() == GeomAbs_BezierSurface) {
        // Other CAD systems often write flat faces as splines: treat them as the planes they are.
        GeomLib_IsPlanarSurface flat(BRep_Tool::Surface(face), planarTolerance);
        if (flat.IsPlanar()) {
          surface.planar = true;
          gp_Dir n = flat.Plan().Axis().Direction();
          if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
          surface.planeNormal = {n.X(), n.Y(), n.Z()};
        }
      }
    }
  }
};

}  // namespace

void silenceKernelMessages() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    messenger->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  });
}

Model ModelBuilder::build(const TopoDS_Shape& shape, const std::string& source) {
  Model model;
  auto kernel = std::make_shared<GeometryKernel>();
  kernel->shape = shape;
  model.source_ = source;
  Builder b{&model,
            kernel.get(),
            model.volumes_,
            model.shells_,
            model.surfaces_,
            model.loops_,
            model.curves_,
            model.vertices_,
            model.notes_,
            {},
            {},
            {}};
  try {
    Bnd_Box box;
    BRepBndLib::AddOptimal(shape, box, false, false);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    model.box_.add({x0, y0, z0});
    model.box_.add({x1, y1, z1});
    const double diagonal = std::max(model.box_.diagonal(), 1e-9);
    // Display tessellation (made on first use): fine enough that holes look round.
    kernel->displayDeflection = 0.002 * diagonal;
    b.collectVolumes();
    b.collectLoops();
    b.collectCurvesAndVertices(0.002 * diagonal);
    b.computeLoopAngles();
    b.computeSurfaceFacts();
  } catch (const Standard_Failure& failure) {
    throw GeometryError(source + ": the geometry kernel failed while reading the topology: " +
                        failure.GetMessageString());
  }
  model.kernel_ = std::move(kernel);
  return model;
}

Vec3 occt::surfaceNormalAt(const Model& model, Id surfaceId, Vec3 p) {
  const Surface& s = model.surface(surfaceId);
  if (!model.kernel())
    throw GeometryError(displayName(EntityKind::Surface, s.id) + ": no geometry");
  try {
    const Vec3 n = faceNormalAt(model.kernel()->faces[static_cast<size_t>(s.id - 1)], p);
    if (norm(n) == 0)
      throw GeometryError(displayName(EntityKind::Surface, s.id) + ": normal undefined at " +
                          formatPoint(p));
    return n;
  } catch (const Standard_Failure& failure) {
    throw GeometryError(displayName(EntityKind::Surface, s.id) + ": " + failure.GetMessageString());
  }
}

}  // namespace iastudio
