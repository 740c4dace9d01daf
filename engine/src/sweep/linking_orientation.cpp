// Turning every linking surface's i-j labels so that +j runs along the sweep (see sweep.h).

#include "sweep/linking_orientation.h"

#include <cmath>
#include <deque>
#include <map>

#include "iastudio/error.h"

namespace iastudio {

namespace {

class LinkingOrienter {
 public:
  explicit LinkingOrienter(const SweepContext& c)
      : c_(c), m_(c.model), sources_(c.sources), targets_(c.targets), linking_(c.linking) {}

  ById<int> run() {
    orientLinkingSurfaces();
    return std::move(curveWeight_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { c_.fail(why); }

  /// Out of this volume: which way a source or target faces.
  Vec3 normalOf(Id surface, Vec3 at) const {
    return outwardNormal(m_, surface, c_.spec.volume, at);
  }
  /// As the surface's loops are stored: with them it tells the surface's side of a curve, the
  /// same from either volume of a merged surface.
  Vec3 storedNormalOf(Id surface, Vec3 at) const {
    return outwardNormal(m_, surface, m_.surface(surface).volume, at);
  }

  // ---- orientation of the linking surfaces -------------------------------------------------

  struct UseRef {
    Id surface;
    size_t loop, index;  // index into the analysis' loops and the loop's uses
  };

  /// Walking direction of a use near its curve's middle, and that point.
  std::pair<Vec3, Vec3> walkAtMiddle(const CurveUse& use) const {
    const Curve& c = m_.curve(use.curve);
    Vec3 along = c.endPoint - c.startPoint;
    if (c.polyline.size() > 2) {
      const size_t i = c.polyline.size() / 2;
      along = c.polyline[i] - c.polyline[i - 1];
    }
    if (norm(along) == 0) along = c.startTangent;
    return {c.midpoint, use.sense > 0 ? normalized(along) : -normalized(along)};
  }

  /// Direction into the surface from the middle of a use (left of the walking direction).
  Vec3 inwardAt(Id surface, const CurveUse& use) const {
    const auto [at, walk] = walkAtMiddle(use);
    return normalized(cross(storedNormalOf(surface, at), walk));
  }

  void orientLinkingSurfaces() {
    rotation_ = ById<int>(m_.surfaces().size(), -1);
    // Uses of every curve on linking surfaces.
    std::map<Id, std::vector<UseRef>> linkingUses;
    for (Id s : linking_) {
      const SurfaceAnalysis& a = c_.analyses[s];
      for (size_t l = 0; l < a.loops.size(); ++l) {
        const Loop& loop = m_.loop(a.loops[l].loop);
        for (size_t k = 0; k < loop.uses.size(); ++k)
          linkingUses[loop.uses[k].curve].push_back({s, l, k});
      }
    }
    std::deque<Id> queue;
    auto require = [&](Id s, int rotation, const std::string& because) {
      if (rotation_[s] == -1) {
        rotation_[s] = rotation;
        reason_[s] = because;
        queue.push_back(s);
      } else if (rotation_[s] != rotation) {
        fail("linking " + displayName(EntityKind::Surface, s) +
             " cannot have its j direction run from source to target (" + reason_[s] + ", but " +
             because + ")");
      }
    };
    // Seeds: uses on a source or target; the surface's side of the curve says top or bottom.
    for (Id s : linking_) {
      const SurfaceAnalysis& a = c_.analyses[s];
      for (size_t l = 0; l < a.loops.size(); ++l) {
        const Loop& loop = m_.loop(a.loops[l].loop);
        for (size_t k = 0; k < loop.uses.size(); ++k) {
          const CurveUse& use = loop.uses[k];
          for (Id g : m_.curve(use.curve).surfaces) {
            const bool isSource = sources_.count(g) > 0;
            if (!isSource && !targets_.count(g)) continue;
            const Vec3 n = normalOf(g, m_.curve(use.curve).midpoint);
            const Vec3 sweepHere = isSource ? -n : n;
            const double side = dot(inwardAt(s, use), sweepHere);
            if (std::abs(side) < 0.05)
              fail("linking " + displayName(EntityKind::Surface, s) + " meets " +
                   (isSource ? "source " : "target ") + displayName(EntityKind::Surface, g) +
                   " at " + displayName(EntityKind::Curve, use.curve) +
                   " without leaving it along the sweep");
            const Label want = side > 0 ? Label::PlusI : Label::MinusI;
            const int rotation =
                (static_cast<int>(want) - static_cast<int>(a.loops[l].labels[k]) + 8) % 4;
            require(s, rotation,
                    displayName(EntityKind::Curve, use.curve) + " on " +
                        (isSource ? "source " : "target ") + displayName(EntityKind::Surface, g) +
                        " is its " + (side > 0 ? "top" : "bottom") + " edge");
          }
        }
      }
    }
    // Propagate across curves shared by linking surfaces.
    while (!queue.empty()) {
      const Id s = queue.front();
      queue.pop_front();
      const SurfaceAnalysis& a = c_.analyses[s];
      for (size_t l = 0; l < a.loops.size(); ++l) {
        const Loop& loop = m_.loop(a.loops[l].loop);
        for (size_t k = 0; k < loop.uses.size(); ++k) {
          const CurveUse& use = loop.uses[k];
          const Label mine = effectiveLabel(s, l, k);
          for (const UseRef& other : linkingUses[use.curve]) {
            if (other.surface == s) continue;
            const SurfaceAnalysis& b = c_.analyses[other.surface];
            const CurveUse& theirs = m_.loop(b.loops[other.loop].loop).uses[other.index];
            Label want;
            if (!isI(mine)) {
              // Same weight along the curve: +j where both walk it the same way as the sweep.
              const int weight = (mine == Label::PlusJ ? 1 : -1) * use.sense;
              want = weight * theirs.sense > 0 ? Label::PlusJ : Label::MinusJ;
            } else {
              // An i-curve: the other surface's side of it, against this one's j direction.
              const Vec3 sweepHere = mine == Label::PlusI ? inwardAt(s, use) : -inwardAt(s, use);
              want = dot(inwardAt(other.surface, theirs), sweepHere) > 0 ? Label::PlusI
                                                                         : Label::MinusI;
            }
            const int rotation = (static_cast<int>(want) -
                                  static_cast<int>(b.loops[other.loop].labels[other.index]) + 8) %
                                 4;
            require(other.surface, rotation,
                    "it shares " + displayName(EntityKind::Curve, use.curve) + " with " +
                        displayName(EntityKind::Surface, s));
          }
        }
      }
    }
    for (Id s : linking_)
      if (rotation_[s] == -1)
        fail(displayName(EntityKind::Surface, s) + " touches no source or target");
    // Weights along each curve's own direction; every linking use must agree.
    curveWeight_ = ById<int>(m_.curves().size(), 0);
    ById<char> seen(m_.curves().size(), 0);
    for (Id s : linking_) {
      const SurfaceAnalysis& a = c_.analyses[s];
      for (size_t l = 0; l < a.loops.size(); ++l) {
        const Loop& loop = m_.loop(a.loops[l].loop);
        for (size_t k = 0; k < loop.uses.size(); ++k) {
          const Label label = effectiveLabel(s, l, k);
          const Id c = loop.uses[k].curve;
          const int w = isI(label) ? 0 : (label == Label::PlusJ ? 1 : -1) * loop.uses[k].sense;
          const bool onGroup =
              std::any_of(m_.curve(c).surfaces.begin(), m_.curve(c).surfaces.end(),
                          [&](Id g) { return sources_.count(g) || targets_.count(g); });
          if (onGroup && w != 0)
            fail(displayName(EntityKind::Curve, c) +
                 " bounds a source or target yet runs along the sweep on " +
                 displayName(EntityKind::Surface, s));
          if (seen[c] && curveWeight_[c] != w)
            fail(displayName(EntityKind::Curve, c) +
                 " runs along the sweep on one linking surface and " + "not on another (" +
                 displayName(EntityKind::Surface, s) + ")");
          seen[c] = 1;
          curveWeight_[c] = w;
        }
      }
    }
  }

  Label effectiveLabel(Id s, size_t l, size_t k) const {
    return rotated(c_.analyses[s].loops[l].labels[k], rotation_[s]);
  }

  const SweepContext& c_;
  const Model& m_;
  const std::set<Id>& sources_;
  const std::set<Id>& targets_;
  const std::set<Id>& linking_;
  ById<int> rotation_;
  std::map<Id, std::string> reason_;
  ById<int> curveWeight_;
};

}  // namespace

Vec3 outwardNormal(const Model& model, Id surface, Id volume, Vec3 at) {
  const double sense = outwardSense(model.surface(surface), volume);
  try {
    return sense * model.surfaceNormalAt(surface, at);
  } catch (const std::exception&) {
    return sense * model.surface(surface).planeNormal;
  }
}

ById<int> linkingCurveWeights(const SweepContext& context) {
  return LinkingOrienter(context).run();
}

}  // namespace iastudio
