#include "count_labels.h"

#include "iastudio/error.h"
#include "polyline_point.h"

namespace iastudio::ui {

namespace {

/// `at` lifted by `lift` along the sum of the normals of `surfaces` there.
Vec3 lifted(const Model& model, const std::vector<Id>& surfaces, const Vec3& at, double lift) {
  Vec3 out{0, 0, 0};
  for (Id s : surfaces) {
    try {
      out = out + model.surfaceNormalAt(s, at);
    } catch (const Error&) {
      // A surface the kernel cannot evaluate there adds nothing to the direction.
    }
  }
  // Between two volumes of an assembly the normals cancel: the count stays on the curve.
  return norm(out) > 1e-6 ? at + lift * normalized(out) : at;
}

}  // namespace

std::vector<std::vector<Vec3>> countAnchors(const Model& model, double lift) {
  std::vector<std::vector<Vec3>> anchors;
  anchors.reserve(model.curves().size());
  for (const Curve& c : model.curves()) {
    const std::vector<Id>& surfaces = model.surfacesOfCurve(c.id);
    std::vector<Vec3> places{lifted(model, surfaces, c.midpoint, lift)};
    if (c.polyline.size() >= 2)
      for (const double share : {0.25, 0.75})
        places.push_back(lifted(model, surfaces, pointAlong(c.polyline, share, c.midpoint), lift));
    anchors.push_back(std::move(places));
  }
  return anchors;
}

}  // namespace iastudio::ui
