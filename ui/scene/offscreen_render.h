#pragma once
// Renders a model's scene to a PNG without a window, for the CLI and the render tests.

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "camera_view.h"
#include "headless_context.h"
#include "iastudio/topology.h"
#include "model_scene.h"

namespace iastudio::ui {

struct RenderOptions {
  int width = 480;
  int height = 360;
  CameraView view = CameraView::Iso;
  std::optional<CameraState> camera;  ///< when set, used instead of `view` (the GUI's camera)
  RenderBackend backend = RenderBackend::OSMesa;
  std::optional<PickedEntity> highlight;
  std::optional<SurfaceOverlay> overlay;  ///< vertex types and labels of one surface
  std::optional<SweepOverlay> sweep;      ///< linking sets, super-vertices, paths
  std::vector<Id> emphasizedCurves;       ///< drawn thick (a constraint row's curves)
  std::set<Id> hiddenVolumes;             ///< not drawn (to see inside an assembly)
  std::vector<long> intervals;            ///< solved intervals per curve (node marks, counts)
  std::vector<double> curveRatios;        ///< per curve: colour curves by f with a colour bar
  SurfaceDisplay surfaces = SurfaceDisplay::Shaded;
  /// Fonts, lines and points times this (SceneStyle::pixelScale); see exportPixelScale.
  double pixelScale = 1.0;
  /// Makes the OSMesa context; only processes linked with the OSMesa library can provide it.
  std::function<std::unique_ptr<HeadlessContext>(int width, int height)> osMesaContext;
};

/// The pixel scale that makes a picture of `width` x `height` read like a view of
/// `viewWidth` x `viewHeight`: the smaller of the two ratios, never below 1 (a picture smaller
/// than the view keeps the view's sizes).
[[nodiscard]] double exportPixelScale(int width, int height, int viewWidth, int viewHeight);

/// Renders and writes `output` (PNG). @throws std::runtime_error with the reason (no context,
/// no display for glx, osmesa without a context factory, unwritable output).
void renderModelToPng(const Model& model, const RenderOptions& options, const std::string& output);

}  // namespace iastudio::ui
