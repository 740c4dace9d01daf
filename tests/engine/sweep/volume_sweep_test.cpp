// Sweep volume constraints on the paper's examples: linking sets, the searches' paths, the rows
// that couple holes to the outer shell, Figure 10's target-side search, Figure 11's three blind
// hole cases, and contradictory fixed counts traced to the volume row. Curves are named by their
// midpoints.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "support/test_solids.h"

using namespace iastudio;
using iastudio::test::curveAt;

namespace {

Settings sweepAlongMinusZ(const Model& m) {
  Settings s;
  for (const Volume& v : m.volumes()) s.sweeps[v.id].direction = Vec3{0, 0, -1};
  return s;
}

using Form = std::map<Id, long>;

Form form(const ConstraintRow& r) {
  Form f;
  for (const Term& t : r.terms) f[t.curve] = t.coefficient;
  return f;
}
Form negated(Form f) {
  for (auto& [c, v] : f) v = -v;
  return f;
}

/// The volume rows of a kind that survive the reduction (inequalities always survive).
std::vector<const ConstraintRow*> kept(const ConstraintSystem& s, const std::string& kindPrefix) {
  const std::set<int> independent(s.reduction.independent.begin(), s.reduction.independent.end());
  std::vector<const ConstraintRow*> rows;
  for (const ConstraintRow& r : s.rows)
    if (r.origin.entityKind == EntityKind::Volume &&
        rowKindName(r.origin.kind).rfind(kindPrefix, 0) == 0 &&
        (r.sense != Sense::Equal || independent.count(r.id)))
      rows.push_back(&r);
  return rows;
}

/// Whether an equality row says a + b + ... = c + d + ... (either way round).
bool says(const ConstraintRow& r, std::vector<Id> left, std::vector<Id> right) {
  Form want;
  for (Id c : left) want[c] += 1;
  for (Id c : right) want[c] -= 1;
  for (auto it = want.begin(); it != want.end();)
    it = it->second == 0 ? want.erase(it) : std::next(it);
  return r.rhs == 0 && (form(r) == want || form(r) == negated(want));
}

/// Curves running along z (the sweep) whose midpoint height is z.
std::vector<Id> verticalsAt(const Model& m, double z) {
  std::vector<Id> ids;
  for (const Curve& c : m.curves())
    if (std::abs(c.startTangent.z) > 0.99 && std::abs(c.midpoint.z - z) < 1e-6) ids.push_back(c.id);
  return ids;
}

const LinkingSet* setOfKind(const VolumeSweep& v, LinkingSetKind kind) {
  for (const LinkingSet& l : v.linkingSets)
    if (l.kind == kind) return &l;
  return nullptr;
}

}  // namespace

TEST(Sweep, ThroughHoleBlockCouplesTheHoleToTheShellWithOneEquality) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
  ASSERT_EQ(s.sweeps.size(), 1u);
  const VolumeSweep& v = s.sweeps[0];
  ASSERT_EQ(v.linkingSets.size(), 2u);
  EXPECT_EQ(v.linkingSets[0].kind, LinkingSetKind::OuterShell);
  EXPECT_EQ(v.linkingSets[0].surfaces.size(), 4u);
  EXPECT_EQ(v.linkingSets[1].kind, LinkingSetKind::ThroughHole);
  ASSERT_EQ(v.superVertices.size(), 2u);
  EXPECT_EQ(v.superVertices[0].subVertices.size(),
            2u);  // the source's outer loop and the hole: two sub-vertices
  const auto rows = kept(s, "sweep");
  ASSERT_EQ(rows.size(), 1u);
  const Id seam = curveAt(m, {2.75, 1.5, 1});
  const auto outer = verticalsAt(m, 1);
  bool coupled = false;
  for (Id o : outer) coupled = coupled || (o != seam && says(*rows[0], {seam}, {o}));
  EXPECT_TRUE(coupled) << rows[0]->text;
  EXPECT_TRUE(s.reduction.consistent());
}

TEST(Sweep, BlindHoleBlockDetectsTheBlindHoleAndKeepsItAboveTheTarget) {
  const Model m = buildExample("blind-hole-block");
  const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
  const VolumeSweep& v = s.sweeps[0];
  const LinkingSet* blind = setOfKind(v, LinkingSetKind::BlindHole);
  ASSERT_NE(blind, nullptr);
  EXPECT_EQ(blind->surfaces.size(), 2u);  // the two half cylinders
  // The search from the top's hole loop cannot reach the target: flagged blind, ends at the
  // hole bottom (a source at mid depth).
  bool blindPath = false;
  for (const SweepPath& p : v.paths)
    if (p.blind && p.linkingSet == blind->id && v.superVertices[p.toSuperVertex - 1].source)
      blindPath = true;
  EXPECT_TRUE(blindPath);
  // Paper eq. 6: I26 < I1 + I13; here hole depth <= upper wall + lower wall - 1.
  const auto order = kept(s, "sweep-order");
  ASSERT_EQ(order.size(), 1u);
  const ConstraintRow& r = *order[0];
  EXPECT_EQ(r.sense, Sense::GreaterEqual);
  EXPECT_EQ(r.rhs, 1);
  const Form f = form(r);
  ASSERT_EQ(f.size(), 3u) << r.text;
  int upper = 0, lower = 0, hole = 0;
  for (const auto& [c, coefficient] : f) {
    const Curve& curve = m.curve(c);
    const bool onHole =
        std::abs(std::hypot(curve.midpoint.x - 2, curve.midpoint.y - 2) - 0.8) < 1e-6;
    if (onHole && coefficient == -1) ++hole;
    if (!onHole && coefficient == 1 && std::abs(curve.midpoint.z - 2.25) < 1e-6) ++upper;
    if (!onHole && coefficient == 1 && std::abs(curve.midpoint.z - 0.75) < 1e-6) ++lower;
  }
  EXPECT_EQ(upper, 1) << r.text;
  EXPECT_EQ(lower, 1) << r.text;
  EXPECT_EQ(hole, 1) << r.text;
  EXPECT_NE(r.text.find("(blind hole, "), std::string::npos) << r.text;
  EXPECT_TRUE(kept(s, "sweep-path").empty());  // nothing else couples: the walls' rows suffice
}

TEST(Sweep, CamShaftHasTheFigure7Coupling) {
  const Model m = buildExample("cam-shaft");
  const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
  const VolumeSweep& v = s.sweeps[0];
  ASSERT_EQ(v.superVertices.size(), 3u);  // cam top, cylinder top (sources), cam bottom (target)
  int sources = 0;
  for (const SuperVertex& g : v.superVertices) {
    sources += g.source;
    EXPECT_EQ(g.subVertices.size(), 2u);
  }
  EXPECT_EQ(sources, 2);
  ASSERT_EQ(v.linkingSets.size(), 3u);
  EXPECT_NE(setOfKind(v, LinkingSetKind::OuterShell), nullptr);   // cam flanks
  EXPECT_NE(setOfKind(v, LinkingSetKind::ThroughHole), nullptr);  // bore
  EXPECT_NE(setOfKind(v, LinkingSetKind::BossStep), nullptr);     // cylinder side
  EXPECT_EQ(setOfKind(v, LinkingSetKind::OuterShell)->surfaces.size(), 4u);
  const Id cylinderSeam = curveAt(m, {1.2, 0, 2.75});
  const Id boreSeam = curveAt(m, {0.5, 0, 2});
  // The path from the cylinder top's outer loop runs down the cylinder side into the cam-top
  // super-vertex and on down a flank: +cylinder seam +flank vertical.
  bool throughCamTop = false;
  for (const SweepPath& p : v.paths) {
    if (p.steps.size() != 2 || p.steps[0].curve != cylinderSeam) continue;
    throughCamTop = p.steps[0].weight == 1 && p.steps[1].weight == 1 &&
                    std::abs(m.curve(p.steps[1].curve).midpoint.z - 0.75) < 1e-6 && !p.blind;
  }
  EXPECT_TRUE(throughCamTop);
  // "K is an edge extending through the interior hole": bore = cylinder side + cam flank.
  const auto rows = kept(s, "sweep");
  ASSERT_EQ(rows.size(), 1u);
  bool figure7 = false;
  for (Id flank : verticalsAt(m, 0.75))
    figure7 = figure7 || says(*rows[0], {boreSeam}, {cylinderSeam, flank});
  EXPECT_TRUE(figure7) << rows[0]->text;
}

TEST(Sweep, Figure10HoleOnTheTargetIsFoundFromTheTargetSide) {
  const Model m = buildExample("fig10-target-hole");
  const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
  const VolumeSweep& v = s.sweeps[0];
  // The only source has a single loop: a search from sources alone would never enter the hole.
  for (const SuperVertex& g : v.superVertices)
    if (g.source) {
      EXPECT_EQ(g.subVertices.size(), 1u);
    }
  bool fromTarget = false;
  for (const SweepPath& p : v.paths)
    fromTarget = fromTarget || (!v.superVertices[p.fromSuperVertex - 1].source && p.blind &&
                                v.linkingSets[p.linkingSet - 1].kind == LinkingSetKind::BlindHole);
  EXPECT_TRUE(fromTarget);
  const auto order = kept(s, "sweep-order");
  ASSERT_EQ(order.size(), 1u);
  const Id holeDepth = curveAt(m, {2.8, 2, 0.75});
  bool row = false;
  for (Id outer : verticalsAt(m, 1.5)) {
    Form want{{outer, 1}, {holeDepth, -1}};
    row = row || (outer != holeDepth && form(*order[0]) == want && order[0]->rhs == 1);
  }
  EXPECT_TRUE(row) << order[0]->text;  // hole depth <= height - 1
}

namespace {
/// The order rows of a Figure 11 case as sets of (curve, coefficient) with the holes named.
std::set<std::set<std::pair<std::string, long>>> figure11Rows(const std::string& name, double xTop,
                                                              double xBottom) {
  const Model m = buildExample(name);
  const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
  EXPECT_TRUE(s.reduction.consistent());
  auto nameOf = [&](Id c) -> std::string {
    const Curve& curve = m.curve(c);
    if (std::abs(curve.midpoint.x - (xTop + 0.6)) < 1e-6 && curve.midpoint.z > 1.5)
      return "top hole";
    if (std::abs(curve.midpoint.x - (xBottom + 0.6)) < 1e-6 && curve.midpoint.z < 1.5)
      return "bottom hole";
    if (std::abs(curve.startTangent.z) > 0.99 && std::abs(curve.midpoint.z - 1.5) < 1e-6)
      return "height";
    return "curve " + std::to_string(c);
  };
  std::set<std::set<std::pair<std::string, long>>> rows;
  for (const ConstraintRow* r : kept(s, "sweep-order")) {
    EXPECT_EQ(r->rhs, 1);
    std::set<std::pair<std::string, long>> named;
    for (const Term& t : r->terms) named.insert({nameOf(t.curve), t.coefficient});
    rows.insert(named);
  }
  return rows;
}
}  // namespace

TEST(Sweep, Figure11BlindHolesFromBothSides) {
  using Named = std::set<std::pair<std::string, long>>;
  // A: apart in plan, each hole only stays short of the opposite side.
  EXPECT_EQ(
      figure11Rows("fig11-a", 1.5, 4.5),
      (std::set<Named>{{{"height", 1}, {"top hole", -1}}, {{"height", 1}, {"bottom hole", -1}}}));
  // B: coaxial; the depths together leave at least one layer.
  EXPECT_EQ(figure11Rows("fig11-b", 3.0, 3.0),
            (std::set<Named>{{{"height", 1}, {"top hole", -1}, {"bottom hole", -1}}}));
  // C: partial overlap: as B (the joint row implies each hole's own row).
  EXPECT_EQ(figure11Rows("fig11-c", 2.6, 3.4),
            (std::set<Named>{{{"height", 1}, {"top hole", -1}, {"bottom hole", -1}}}));
}

TEST(Sweep, PlateWithNHolesKeepsNCouplingRows) {
  for (int n : {1, 9, 40}) {
    const Model m = buildExample("plate-holes-" + std::to_string(n));
    const ConstraintSystem s = buildConstraintSystem(m, sweepAlongMinusZ(m));
    EXPECT_EQ(kept(s, "sweep").size(), static_cast<size_t>(n)) << "N = " << n;
    EXPECT_EQ(s.sweeps[0].linkingSets.size(), static_cast<size_t>(n) + 1);
  }
}

TEST(Sweep, AutoSweepFindsTheExtrusionDirection) {
  for (const char* name : {"through-hole-block", "l-block", "cam-shaft", "fig11-b"}) {
    const Model m = buildExample(name);
    Settings settings;
    settings.sweeps[1].automatic = true;
    const ConstraintSystem s = buildConstraintSystem(m, settings);
    ASSERT_TRUE(s.sweeps[0].spec.direction.has_value()) << name;
    EXPECT_NEAR(std::abs(s.sweeps[0].spec.direction->z), 1, 1e-9) << name;
  }
}

// Between a direction and its opposite (the same caps), the automatic sweep takes the one a
// Cubit user would: many-to-one (the cam's two tops onto its bottom, the block's top and blind
// hole bottom onto its bottom), not one source onto two targets; and it says so.
TEST(Sweep, AutoSweepPrefersManyToOneAndSaysWhy) {
  for (const char* name : {"cam-shaft", "blind-hole-block"}) {
    const Model m = buildExample(name);
    Settings settings;
    settings.sweeps[1].automatic = true;
    const ConstraintSystem s = buildConstraintSystem(m, settings);
    const VolumeSweep& sweep = s.sweeps[0];
    ASSERT_TRUE(sweep.spec.direction.has_value()) << name;
    EXPECT_NEAR(sweep.spec.direction->z, -1, 1e-9) << name;
    EXPECT_EQ(sweep.spec.sources.size(), 2u) << name;
    EXPECT_EQ(sweep.spec.targets.size(), 1u) << name;
    ASSERT_FALSE(sweep.notes.empty()) << name;
    EXPECT_NE(sweep.notes.front().find("(0, 0, -1) found automatically: 2 sources, 1 target"),
              std::string::npos)
        << sweep.notes.front();
  }
}

TEST(Sweep, BadDesignationsAreRefusedNamingTheEntity) {
  const Model m = buildExample("through-hole-block");
  Id top = 0, bottom = 0, front = 0;
  for (const Surface& f : m.surfaces()) {
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
    if (f.planar && f.planeNormal.z < -0.5) bottom = f.id;
    if (f.planar && f.planeNormal.y < -0.5) front = f.id;
  }
  Settings s;
  s.sweeps[1] = {1, {top}, {front}, std::nullopt, false, {}};
  EXPECT_NE(test::buildFailure(m, s).find("volume 1: source surface " + std::to_string(top) +
                                          " and target surface " + std::to_string(front) +
                                          " share curve"),
            std::string::npos)
      << test::buildFailure(m, s);
  s.sweeps[1] = {1, {top}, {top}, std::nullopt, false, {}};
  EXPECT_EQ(test::buildFailure(m, s),
            "volume 1: surface " + std::to_string(top) + " is both a source and a target");
  s.sweeps[1] = {1, {top}, {}, std::nullopt, false, {}};
  EXPECT_EQ(test::buildFailure(m, s), "volume 1: no target surface");
  s.sweeps[1] = {1, {top}, {99}, std::nullopt, false, {}};
  EXPECT_EQ(test::buildFailure(m, s), "surface 99 does not exist (the model has 7 surfaces)");
  // A linking surface the user paved cannot carry the sweep's layers.
  s.sweeps[1] = {1, {top}, {bottom}, std::nullopt, false, {}};
  s.surfaces[front].scheme = Scheme::Pave;
  EXPECT_EQ(test::buildFailure(m, s).rfind("volume 1: linking surface " + std::to_string(front) +
                                               " must be mapped or submapped, but is pave",
                                           0),
            0u)
      << test::buildFailure(m, s);
  // Sweeping sideways: the caps become linking surfaces and they are paved (a round hole).
  Settings sideways;
  sideways.sweeps[1].direction = Vec3{0, 1, 0};
  EXPECT_NE(test::buildFailure(m, sideways).find("must be mapped or submapped"), std::string::npos);
  Settings both;
  both.sweeps[1] = {1, {top}, {bottom}, Vec3{0, 0, -1}, false, {}};
  EXPECT_NE(test::buildFailure(m, both).find("one of them"), std::string::npos);
}

TEST(Sweep, ContradictoryFixedCurvesAreTracedToTheVolumeRow) {
  const Model m = buildExample("through-hole-block");
  Settings s = sweepAlongMinusZ(m);
  const Id seam = curveAt(m, {2.75, 1.5, 1});
  const Id corner = curveAt(m, {0, 0, 1});
  s.curves[seam] = {std::nullopt, 6.0, Firmness::Hard, std::nullopt, std::nullopt};
  s.curves[corner] = {std::nullopt, 5.0, Firmness::Hard, std::nullopt, std::nullopt};
  const ConstraintSystem system = buildConstraintSystem(m, s);
  ASSERT_FALSE(system.reduction.consistent());
  const std::string& text = system.reduction.conflictText;
  EXPECT_NE(text.find("curve " + std::to_string(seam) + " fixed = 6"), std::string::npos) << text;
  EXPECT_NE(text.find("curve " + std::to_string(corner) + " fixed = 5"), std::string::npos) << text;
  EXPECT_NE(text.find("volume 1 (through hole"), std::string::npos) << text;
}

TEST(Sweep, AnAutomaticSweepThatFitsNoDirectionLeavesOnlyThatVolumeUnswept) {
  // A box and a sphere (made by gmsh: Box {0,0,0,1,1,1}, Sphere {3,0.5,0.5,0.5}): the sphere has
  // no planar face to sweep from. Asked to sweep every volume automatically, the box sweeps, the
  // sphere is left unswept with its reason, and the model solves.
  const Model m = importModel(std::string(IASTUDIO_DATA_DIR) + "/box-and-sphere.step");
  ASSERT_EQ(m.volumes().size(), 2u);
  Settings settings;
  for (const Volume& v : m.volumes()) settings.sweeps[v.id].automatic = true;
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  ASSERT_EQ(system.sweeps.size(), 1u);
  EXPECT_EQ(system.sweeps[0].spec.volume, 1);
  ASSERT_EQ(system.unswept.size(), 1u);
  EXPECT_EQ(system.unswept[0],
            "volume 2: no sweep direction fits (no planar surface to sweep from)");
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  for (const ConstraintRow& r : system.rows)
    EXPECT_TRUE(r.satisfiedBy(solution.result.x)) << r.text;
  // The box's four edges along its sweep carry one layer count.
  const Vec3 d = *system.sweeps[0].spec.direction;
  std::set<long> layers;
  for (Id s : m.volume(1).surfaces)
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses) {
        const Curve& c = m.curve(u.curve);
        if (std::abs(std::abs(dot(normalized(c.endPoint - c.startPoint), d)) - 1) < 1e-9)
          layers.insert(intervalOf(solution.result.x, c.id));
      }
  EXPECT_EQ(layers.size(), 1u);
  // A sweep the user designates (by direction) that cannot fit is still refused, by name.
  settings.sweeps[2] = {};
  settings.sweeps[2].direction = Vec3{1, 0, 0};
  try {
    (void)buildConstraintSystem(m, settings);
    ADD_FAILURE() << "the sphere's designated sweep was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("volume 2"), std::string::npos) << e.what();
  }
}
