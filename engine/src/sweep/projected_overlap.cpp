// Boost.Geometry does the polygon intersection; this file only builds the projected rings.

#include "sweep/projected_overlap.h"

// Boost 1.74's rescale policy trips GCC 12's maybe-uninitialized analysis where it is
// instantiated, i.e. in this file; the warning is about Boost's code, not ours.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

namespace iastudio {

namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;

struct Plane {
  Vec3 u, v;
};

Plane planeNormalTo(Vec3 d) {
  const Vec3 seed = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(d, seed));
  return {u, cross(d, u)};
}

bg::model::ring<Point> ring(const Model& model, const Loop& loop, const Plane& plane) {
  bg::model::ring<Point> r;
  for (const CurveUse& use : loop.uses) {
    std::vector<Vec3> line = model.curve(use.curve).polyline;
    if (use.sense < 0) std::reverse(line.begin(), line.end());
    for (size_t i = 0; i + 1 < line.size(); ++i)
      r.push_back(Point(dot(line[i], plane.u), dot(line[i], plane.v)));
  }
  return r;
}

MultiPolygon project(const Model& model, const std::vector<Id>& surfaces, const Plane& plane) {
  MultiPolygon result;
  for (Id s : surfaces) {
    Polygon polygon;
    for (Id loopId : model.surface(s).loops) {
      const Loop& loop = model.loop(loopId);
      if (loop.outer)
        polygon.outer() = ring(model, loop, plane);
      else
        polygon.inners().push_back(ring(model, loop, plane));
    }
    bg::correct(polygon);
    result.push_back(polygon);
  }
  return result;
}

}  // namespace

double projectedOverlapArea(const Model& model, const std::vector<Id>& a, const std::vector<Id>& b,
                            Vec3 direction) {
  const Plane plane = planeNormalTo(normalized(direction));
  const MultiPolygon pa = project(model, a, plane), pb = project(model, b, plane);
  double area = 0;
  for (const Polygon& x : pa)
    for (const Polygon& y : pb) {
      MultiPolygon common;
      bg::intersection(x, y, common);
      area += bg::area(common);
    }
  return area;
}

}  // namespace iastudio
