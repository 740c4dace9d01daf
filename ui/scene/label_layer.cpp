#include "label_layer.h"

#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkFreeTypeLabelRenderStrategy.h>
#include <vtkMapper2D.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSelectVisiblePoints.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <tuple>

namespace iastudio::ui {

namespace {

// Pixels kept free around each text, and more around a mark: "source 1" with a count "7" just
// after it read as "source 17".
constexpr double kGap = 3;
constexpr double kMarkGap = 6;

/// Where a mark may move when its place is taken, in half its width and lines of text, nearest
/// first: up to six lines up or down and a width to either side (the eight names stacked along
/// the bolt of bolted-plates, seen whole at 480 x 360, did not fit within two lines).
std::vector<std::pair<int, int>> markShifts() {
  std::vector<std::pair<int, int>> shifts;
  for (int i = -2; i <= 2; ++i)
    for (int j = -6; j <= 6; ++j) shifts.push_back({i, j});
  std::stable_sort(shifts.begin(), shifts.end(), [](const auto& a, const auto& b) {
    // Up or down first: a name above or below its marker still reads as its own.
    return 2 * std::abs(a.first) + std::abs(a.second) < 2 * std::abs(b.first) + std::abs(b.second);
  });
  return shifts;
}
const std::vector<std::pair<int, int>> kMarkShifts = markShifts();
// A count stays put: it has other places along its curve.
const std::vector<std::pair<int, int>> kCountShifts = {{0, 0}};

}  // namespace

/// The layer's drawing: a 2D mapper that places and renders every label each frame.
class LabelLayerMapper : public vtkMapper2D {
 public:
  static LabelLayerMapper* New();
  vtkTypeMacro(LabelLayerMapper, vtkMapper2D);

  void set(LabelGroup group, std::vector<SceneLabel> labels) {
    groups_[static_cast<size_t>(group)] = std::move(labels);
    order_.clear();
    Modified();
  }
  void setVisible(LabelGroup group, bool on) {
    visible_[static_cast<size_t>(group)] = on;
    Modified();
  }
  [[nodiscard]] bool anyShown() const {
    for (size_t g = 0; g < kLabelGroups; ++g)
      if (visible_[g] && !groups_[g].empty()) return true;
    return false;
  }
  [[nodiscard]] size_t count(LabelGroup group) const {
    return groups_[static_cast<size_t>(group)].size();
  }
  [[nodiscard]] const std::vector<LabelLayer::Placed>& placed() const { return placed_; }
  void setDepthTolerance(double world) {
    depth_->SetToleranceWorld(world);
    Modified();
  }
  void reserve(ReservedFor what, std::optional<ReservedArea> area) {
    reserved_[static_cast<size_t>(what)] = area;
    Modified();
  }

  void RenderOverlay(vtkViewport* viewport, vtkActor2D* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override {
    strategy_->ReleaseGraphicsResources(window);
  }

 protected:
  LabelLayerMapper() {
    visible_.fill(true);
    // The depth buffer's own units are far from linear: VTK's label placement allows 0.002 of
    // them, which let a count 1.2 units behind a plate seen from 6 units show. The allowance is
    // a distance in the model instead (setDepthTolerance), and next to nothing in depth units.
    depth_->SetTolerance(1e-6);
  }

 private:
  /// Marks first, then counts; each group by priority, highest first.
  void sortOnce() {
    if (!order_.empty()) return;
    for (const LabelGroup g :
         {LabelGroup::SweepMarkers, LabelGroup::SurfaceOverlay, LabelGroup::Counts}) {
      const std::vector<SceneLabel>& labels = groups_[static_cast<size_t>(g)];
      std::vector<size_t> byPriority(labels.size());
      std::iota(byPriority.begin(), byPriority.end(), 0);
      std::stable_sort(byPriority.begin(), byPriority.end(),
                       [&](size_t a, size_t b) { return labels[a].priority > labels[b].priority; });
      for (size_t i : byPriority) order_.push_back({g, i});
    }
  }
  vtkTextProperty* textProperty(const SceneLabel& label) {
    const auto key = std::make_tuple(label.ink[0], label.ink[1], label.ink[2], label.fontSize);
    auto& p = textProperties_[key];
    if (!p) {
      p = vtkSmartPointer<vtkTextProperty>::New();
      p->SetColor(label.ink.data());
      p->SetFontSize(label.fontSize);
      p->BoldOn();
      p->SetJustificationToCentered();
      p->SetVerticalJustificationToCentered();
      p->SetBackgroundColor(1, 1, 1);
      p->SetBackgroundOpacity(0.75);
    }
    return p;
  }
  /// The label's extent about its anchor in pixels (x0, x1, y0, y1); the same texts recur.
  /// Only the size is taken from VTK: its bounds of a centred text come out a whole width left
  /// of the anchor (VTK 9.1) where the text is drawn centred on it.
  const std::array<double, 4>& extent(vtkTextProperty* p, const std::string& text, int dpi) {
    auto [it, fresh] = extents_.try_emplace({p, text, dpi});
    if (fresh) {
      double b[4] = {0, 0, 0, 0};
      strategy_->ComputeLabelBounds(p, text, b);
      const double w = std::abs(b[1] - b[0]), h = std::abs(b[3] - b[2]);
      it->second = {-w / 2, w / 2, -h / 2, h / 2};
    }
    return it->second;
  }

  std::array<std::vector<SceneLabel>, kLabelGroups> groups_;
  std::array<bool, kLabelGroups> visible_{};
  std::vector<std::pair<LabelGroup, size_t>> order_;
  std::map<std::tuple<double, double, double, int>, vtkSmartPointer<vtkTextProperty>>
      textProperties_;
  std::map<std::tuple<vtkTextProperty*, std::string, int>, std::array<double, 4>> extents_;
  vtkNew<vtkFreeTypeLabelRenderStrategy> strategy_;
  vtkNew<vtkSelectVisiblePoints> depth_;
  vtkNew<vtkCoordinate> toDisplay_;
  std::vector<LabelLayer::Placed> placed_;
  std::array<std::optional<ReservedArea>, kReservedAreas> reserved_;
};

vtkStandardNewMacro(LabelLayerMapper);

void LabelLayerMapper::RenderOverlay(vtkViewport* viewport, vtkActor2D*) {
  placed_.clear();
  auto* ren = vtkRenderer::SafeDownCast(viewport);
  // Before the window's first frame there is no depth buffer to read.
  if (!ren || !ren->GetRenderWindow() || ren->GetRenderWindow()->GetNeverRendered() ||
      !ren->GetActiveCamera())
    return;
  int width = 0, height = 0, originX = 0, originY = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width <= 0 || height <= 0) return;
  sortOnce();
  const int dpi = ren->GetRenderWindow()->GetDPI();
  vtkCamera* camera = ren->GetActiveCamera();
  const double* eye = camera->GetPosition();
  const double* towardsEye = camera->GetViewPlaneNormal();
  bool depthTested = false;
  for (size_t g = 0; g < kLabelGroups; ++g)
    depthTested |= isDepthTested(static_cast<LabelGroup>(g)) && visible_[g] && !groups_[g].empty();
  std::unique_ptr<float[]> depth;
  if (depthTested) {
    depth_->SetRenderer(ren);
    depth.reset(depth_->Initialize(true));
  }
  toDisplay_->SetCoordinateSystemToWorld();
  ScreenOccupancy room(width, height);
  for (const std::optional<ReservedArea>& a : reserved_)
    if (a)
      room.place({a->x0 * width + a->dx0, a->y0 * height + a->dy0, a->x1 * width + a->dx1,
                  a->y1 * height + a->dy1});
  strategy_->SetRenderer(ren);
  strategy_->StartFrame();
  for (const auto& [group, index] : order_) {
    if (!visible_[static_cast<size_t>(group)]) continue;
    const SceneLabel& label = groups_[static_cast<size_t>(group)][index];
    vtkTextProperty* text = textProperty(label);
    const std::array<double, 4>& e = extent(text, label.text, dpi);
    const bool mark = isMarkGroup(group);
    struct Choice {
      LabelLayer::Placed placed;
      int origin[2];
    };
    std::optional<Choice> chosen, fallback;
    for (size_t a = 0; a < label.anchors.size() && !chosen; ++a) {
      const Vec3& at = label.anchors[a];
      double x[3] = {at.x, at.y, at.z};
      // Behind the camera a point still projects onto the picture.
      if ((x[0] - eye[0]) * towardsEye[0] + (x[1] - eye[1]) * towardsEye[1] +
              (x[2] - eye[2]) * towardsEye[2] >
          0)
        continue;
      // (vtkSelectVisiblePoints::IsPointOccluded answers whether the point is seen.)
      if (isDepthTested(group) && depth && !depth_->IsPointOccluded(x, depth.get())) continue;
      toDisplay_->SetValue(x);
      const double* d = toDisplay_->GetComputedDoubleDisplayValue(ren);
      const double cx = d[0] - originX, cy = d[1] - originY;
      const double line = 1.1 * (e[3] - e[2]), half = 0.5 * (e[1] - e[0]) + kGap;
      for (const auto& [i, j] : mark ? kMarkShifts : kCountShifts) {
        const double sx = i * half, sy = j * line;
        const double gap = mark ? kMarkGap : kGap;
        const ScreenRect r{cx + sx + e[0] - gap, cy + sy + e[2] - gap, cx + sx + e[1] + gap,
                           cy + sy + e[3] + gap};
        const Choice p{
            {group, index, a, r},
            {static_cast<int>(std::lround(d[0] + sx)), static_cast<int>(std::lround(d[1] + sy))}};
        if (room.fits(r)) {
          chosen = p;
          break;
        }
        if (mark && !fallback && r.x1 > 0 && r.y1 > 0 && r.x0 < width && r.y0 < height)
          fallback = p;
      }
    }
    // A mark with no free place is drawn at its first place in the picture all the same.
    if (!chosen) chosen = fallback;
    if (!chosen) continue;
    room.place(chosen->placed.rect);
    strategy_->RenderLabel(chosen->origin, text, label.text);
    placed_.push_back(chosen->placed);
  }
  strategy_->EndFrame();
  strategy_->SetRenderer(nullptr);
}

LabelLayer::LabelLayer() : actor_(vtkSmartPointer<vtkActor2D>::New()) {
  actor_->SetMapper(vtkSmartPointer<LabelLayerMapper>::New());
  actor_->PickableOff();
  actor_->SetVisibility(false);
}

LabelLayer::~LabelLayer() = default;

vtkProp* LabelLayer::prop() const { return actor_; }

namespace {
LabelLayerMapper& mapperOf(vtkActor2D* actor) {
  return *static_cast<LabelLayerMapper*>(actor->GetMapper());
}
}  // namespace

void LabelLayer::set(LabelGroup group, std::vector<SceneLabel> labels) {
  mapperOf(actor_).set(group, std::move(labels));
  actor_->SetVisibility(mapperOf(actor_).anyShown());
}

void LabelLayer::setGroupVisible(LabelGroup group, bool on) {
  mapperOf(actor_).setVisible(group, on);
  actor_->SetVisibility(mapperOf(actor_).anyShown());
}

size_t LabelLayer::count(LabelGroup group) const { return mapperOf(actor_).count(group); }

void LabelLayer::setDepthTolerance(double world) { mapperOf(actor_).setDepthTolerance(world); }

void LabelLayer::reserve(ReservedFor what, std::optional<ReservedArea> area) {
  mapperOf(actor_).reserve(what, area);
}

const std::vector<LabelLayer::Placed>& LabelLayer::lastPlaced() const {
  return mapperOf(actor_).placed();
}

}  // namespace iastudio::ui
