// The paper's example solids. Each is built from planar profiles extruded along z (so its sweep
// along -z is exact) and combined with boolean operations; all sizes are fixed so the
// topology, the ids and the pictures are deterministic.

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Wire.hxx>
#include <cmath>
#include <functional>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <map>

#include "geometry/geometry_kernel.h"
#include "geometry/geometry_module.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/merge.h"

namespace iastudio {

namespace {

gp_Pnt pt(double x, double y, double z) { return gp_Pnt(x, y, z); }

TopoDS_Wire polygonWire(const std::vector<std::pair<double, double>>& xy, double z) {
  BRepBuilderAPI_MakePolygon polygon;
  for (const auto& [x, y] : xy) polygon.Add(pt(x, y, z));
  polygon.Close();
  return polygon.Wire();
}

/// A full circle in the plane z, counter-clockwise around +z; split into `pieces` arcs when > 1
/// (the paper's holes have two vertical curves, so their walls are two half cylinders).
TopoDS_Wire circleWire(double cx, double cy, double z, double r, int pieces = 1) {
  const gp_Circ circle(gp_Ax2(pt(cx, cy, z), gp::DZ(), gp::DX()), r);
  BRepBuilderAPI_MakeWire wire;
  if (pieces <= 1) {
    wire.Add(BRepBuilderAPI_MakeEdge(circle).Edge());
  } else {
    for (int k = 0; k < pieces; ++k) {
      const double a0 = 2 * M_PI * k / pieces, a1 = 2 * M_PI * (k + 1) / pieces;
      wire.Add(BRepBuilderAPI_MakeEdge(circle, a0, a1).Edge());
    }
  }
  return wire.Wire();
}

/// A planar face at height z bounded by `outer` with `holes` cut out, extruded by `height`.
TopoDS_Shape extrude(const TopoDS_Wire& outer, const std::vector<TopoDS_Wire>& holes, double z,
                     double height) {
  BRepBuilderAPI_MakeFace face(gp_Pln(pt(0, 0, z), gp::DZ()), outer, true);
  for (const TopoDS_Wire& hole : holes) face.Add(TopoDS::Wire(hole.Reversed()));
  if (!face.IsDone()) throw GeometryError("example profile: face construction failed");
  return BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, height)).Shape();
}

TopoDS_Shape box(double x0, double y0, double x1, double y1, double z0, double z1) {
  return extrude(polygonWire({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, z0), {}, z0, z1 - z0);
}

TopoDS_Shape cylinderZ(double cx, double cy, double r, double z0, double z1) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(pt(cx, cy, z0), gp::DZ()), r, z1 - z0).Shape();
}

TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Cut op(a, b);
  if (!op.IsDone()) throw GeometryError("example: boolean cut failed");
  return op.Shape();
}

TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Fuse op(a, b);
  if (!op.IsDone()) throw GeometryError("example: boolean fuse failed");
  return op.Shape();
}

TopoDS_Shape throughHoleBlock() {
  return extrude(polygonWire({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, 0), {circleWire(2, 1.5, 0, 0.75)}, 0,
                 2);
}

/// Figures 5/6: outer walls split at the hole's depth (two stacked groups of side curves), the
/// hole wall in two halves, the hole bottom a source at mid height.
TopoDS_Shape blindHoleBlock() {
  const TopoDS_Shape lower = box(0, 0, 4, 4, 0, 1.5);
  const TopoDS_Shape upper = extrude(polygonWire({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 1.5),
                                     {circleWire(2, 2, 1.5, 0.8, 2)}, 1.5, 1.5);
  return fuse(lower, upper);
}

/// Figure 2: a cam (base circle and nose circle joined by tangent lines) extruded, a coaxial
/// cylinder on top, a bore through both.
TopoDS_Shape camShaft() {
  const double r1 = 2.0, r2 = 0.9, d = 2.6, h = 1.5;
  const double phi = std::acos((r1 - r2) / d);  // external tangent angle
  const gp_Pnt a1 = pt(r1 * std::cos(phi), r1 * std::sin(phi), 0);
  const gp_Pnt a2 = pt(r1 * std::cos(phi), -r1 * std::sin(phi), 0);
  const gp_Pnt b1 = pt(d + r2 * std::cos(phi), r2 * std::sin(phi), 0);
  const gp_Pnt b2 = pt(d + r2 * std::cos(phi), -r2 * std::sin(phi), 0);
  const gp_Circ base(gp_Ax2(pt(0, 0, 0), gp::DZ(), gp::DX()), r1);
  const gp_Circ nose(gp_Ax2(pt(d, 0, 0), gp::DZ(), gp::DX()), r2);
  BRepBuilderAPI_MakeWire profile;
  profile.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(base, a1, a2, true).Value()).Edge());
  profile.Add(BRepBuilderAPI_MakeEdge(a2, b2).Edge());
  profile.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(nose, b2, b1, true).Value()).Edge());
  profile.Add(BRepBuilderAPI_MakeEdge(b1, a1).Edge());
  const TopoDS_Shape cam = extrude(profile.Wire(), {}, 0, h);
  const TopoDS_Shape shaft = fuse(cam, cylinderZ(0, 0, 1.2, h, 4.0));
  return cut(shaft, cylinderZ(0, 0, 0.5, -1, 5));
}

TopoDS_Shape plateHoles(int n) {
  const int nx = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int ny = (n + nx - 1) / nx;
  const double pitch = 2.0;
  std::vector<TopoDS_Wire> holes;
  for (int k = 0; k < n; ++k) {
    const int i = k % nx, j = k / nx;
    holes.push_back(circleWire(pitch * (i + 0.5), pitch * (j + 0.5), 0, 0.5));
  }
  return extrude(
      polygonWire({{0, 0}, {pitch * nx, 0}, {pitch * nx, pitch * ny}, {0, pitch * ny}}, 0), holes,
      0, 1.0);
}

/// Figure 10: the source (top) has a single loop, but a blind hole opens onto the target.
TopoDS_Shape fig10TargetHole() { return cut(box(0, 0, 4, 4, 0, 3), cylinderZ(2, 2, 0.8, -1, 1.5)); }

/// Figure 11: a blind hole from the source side (top) and one from the target side (bottom).
TopoDS_Shape fig11(double xTop, double xBottom, double depthTop, double depthBottom) {
  const double h = 3.0;
  TopoDS_Shape solid = box(0, 0, 6, 3, 0, h);
  solid = cut(solid, cylinderZ(xTop, 1.5, 0.6, h - depthTop, h + 1));
  return cut(solid, cylinderZ(xBottom, 1.5, 0.6, -1, depthBottom));
}

TopoDS_Shape lBlock() {
  return extrude(polygonWire({{0, 0}, {4, 0}, {4, 1.5}, {1.5, 1.5}, {1.5, 4}, {0, 4}}, 0), {}, 0,
                 2);
}

/// A compound of separate solids, in this order (the volume ids): the assembly examples, merged
/// by imprintAndMerge after building.
TopoDS_Shape assembly(const std::vector<TopoDS_Shape>& solids) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const TopoDS_Shape& solid : solids) builder.Add(compound, solid);
  return compound;
}

/// Two 6 x 4 plates, a stud (a headless bolt, so it sweeps in one piece, as Cubit users webcut a
/// bolt's head off) through both and a hex nut under the lower plate. Volumes: 1 upper plate,
/// 2 lower plate, 3 stud, 4 nut. Holes fit the stud exactly, so that the merge shares the hole
/// walls with it.
TopoDS_Shape boltedPlates() {
  const double cx = 3, cy = 2, r = 0.5;
  auto plate = [&](double z0, double z1) {
    return extrude(polygonWire({{0, 0}, {6, 0}, {6, 4}, {0, 4}}, z0), {circleWire(cx, cy, z0, r)},
                   z0, z1 - z0);
  };
  std::vector<std::pair<double, double>> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.push_back({cx + 0.9 * std::cos(M_PI / 3 * k), cy + 0.9 * std::sin(M_PI / 3 * k)});
  const TopoDS_Shape nut =
      extrude(polygonWire(hexagon, -0.5), {circleWire(cx, cy, -0.5, r)}, -0.5, 0.5);
  return assembly({plate(1, 2), plate(0, 1), cylinderZ(cx, cy, r, -0.8, 2.6), nut});
}

/// N 4 x 3 x 1 blocks stacked along z, each with a through hole, alternately at x = 1 and x = 3
/// (so every contact imprints two holes on the faces between blocks). Volume k is the k-th from
/// the bottom.
TopoDS_Shape stackedBlocks(int n) {
  std::vector<TopoDS_Shape> blocks;
  for (int k = 0; k < n; ++k)
    blocks.push_back(extrude(polygonWire({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, k),
                             {circleWire(k % 2 == 0 ? 1.0 : 3.0, 1.5, k, 0.4)}, k, 1));
  return assembly(blocks);
}

struct Entry {
  ExampleInfo info;
  std::function<TopoDS_Shape()> build;
};

const std::vector<Entry>& fixedExamples() {
  static const std::vector<Entry> entries = {
      {{"through-hole-block",
        "box with a cylindrical through hole; one-to-one sweep, two linking sets"},
       throughHoleBlock},
      {{"blind-hole-block",
        "box with a blind hole drilled from the top; the hole bottom is a source at mid depth "
        "(many-to-one, paper Figs. 5/6)"},
       blindHoleBlock},
      {{"cam-shaft",
        "lobed cam with a coaxial cylinder on top and a bore through both; two sources, one "
        "target (paper Fig. 2)"},
       camShaft},
      {{"fig10-target-hole",
        "box with a blind hole opening onto the target; single-loop source, two linking sets "
        "(paper Fig. 10)"},
       fig10TargetHole},
      {{"fig11-a",
        "blind holes from the source and the target side, apart in plan: no potential "
        "overlap (paper Fig. 11A)"},
       [] { return fig11(1.5, 4.5, 1.8, 1.8); }},
      {{"fig11-b",
        "coaxial blind holes from the source and the target side: full potential "
        "overlap (paper Fig. 11B)"},
       [] { return fig11(3.0, 3.0, 1.2, 1.2); }},
      {{"fig11-c",
        "blind holes from the source and the target side, offset in plan: partial "
        "potential overlap (paper Fig. 11C)"},
       [] { return fig11(2.6, 3.4, 1.2, 1.2); }},
      {{"l-block", "extruded L profile; submapped caps with a 270 degree corner"}, lBlock},
      {{"bolted-plates",
        "assembly, merged: two plates, a stud through both and a hex nut; the hole walls are "
        "shared with the stud"},
       boltedPlates},
  };
  return entries;
}

const char* const kPlatePrefix = "plate-holes-";
const char* const kStackPrefix = "stacked-blocks-";

/// N of a parametric name ("plate-holes-12": 12), 0 when the rest is not a whole number.
int parameterOf(const std::string& name, const std::string& prefix) {
  const std::string digits = name.substr(prefix.size());
  const bool numeric = !digits.empty() && digits.size() <= 6 &&
                       digits.find_first_not_of("0123456789") == std::string::npos;
  return numeric ? std::stoi(digits) : 0;
}

}  // namespace

namespace occt {

std::vector<ExampleInfo> listExamples() {
  std::vector<ExampleInfo> result;
  for (const Entry& e : fixedExamples()) result.push_back(e.info);
  result.insert(result.begin() + 3, {"plate-holes-N",
                                     "plate with N cylindrical through holes in a grid (e.g. "
                                     "plate-holes-16); for scaling studies"});
  result.push_back({"stacked-blocks-N",
                    "assembly, merged: N blocks stacked, each with a through hole shifted from "
                    "its neighbours' (e.g. stacked-blocks-4); for scaling"});
  return result;
}

Model buildExample(const std::string& name) {
  silenceKernelMessages();
  std::function<TopoDS_Shape()> build;
  for (const Entry& e : fixedExamples())
    if (e.info.name == name) build = e.build;
  if (!build && name.rfind(kPlatePrefix, 0) == 0) {
    const int n = parameterOf(name, kPlatePrefix);
    if (n < 1 || n > 100000)
      throw InputError("example " + name + ": N must be a whole number from 1 to 100000");
    build = [n] { return plateHoles(n); };
  }
  if (!build && name.rfind(kStackPrefix, 0) == 0) {
    const int n = parameterOf(name, kStackPrefix);
    if (n < 1 || n > 1000)
      throw InputError("example " + name + ": N must be a whole number from 1 to 1000");
    build = [n] { return stackedBlocks(n); };
  }
  if (!build) {
    std::string known;
    for (const ExampleInfo& e : listExamples()) known += (known.empty() ? "" : ", ") + e.name;
    throw InputError("unknown example '" + name + "' (known: " + known + ")");
  }
  try {
    Model model = ModelBuilder::build(build(), "example:" + name);
    // The assemblies come merged, as they would be meshed (a single volume is left as built).
    return model.volumes().size() > 1 ? occt::imprintAndMerge(model).model : model;
  } catch (const Standard_Failure& failure) {
    throw GeometryError("example " + name + ": " + failure.GetMessageString());
  }
}

std::optional<Vec3> intendedSweepDirection(const Model& model) {
  if (model.source().rfind("example:", 0) != 0) return std::nullopt;
  return Vec3{0, 0, -1};
}

}  // namespace occt

}  // namespace iastudio
