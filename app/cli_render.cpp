// `render` as the renderers run it (iastudio-render with OSMesa in-process, iastudio-render-gl
// bound to the system's GL dispatch): the scene, the offscreen frame and the image comparison.
// iastudio-cli itself links no VTK and hands `render` to iastudio-render (cli_render_handoff.cpp).

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <vector>

#include "cli_commands.h"
#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/model_solve.h"
#include "iastudio/solver.h"
#include "image_compare.h"
#include "offscreen_render.h"

namespace iastudio::cli {

namespace {

/// This binary renders in-process with these backends; the others are handed to the sibling
/// renderer (one process can bind gl* either to OSMesa or to the system's GL dispatch, not both).
#ifdef IASTUDIO_GLVND_RENDERER
constexpr bool kOsMesaInProcess = false;
constexpr const char* kSibling = "iastudio-render";
#else
constexpr bool kOsMesaInProcess = true;
constexpr const char* kSibling = "iastudio-render-gl";
#endif

std::pair<int, int> parseSize(const std::string& text) {
  const size_t x = text.find('x');
  try {
    if (x != std::string::npos) {
      size_t used = 0;
      const int w = std::stoi(text.substr(0, x), &used);
      if (used == x) {
        const std::string rest = text.substr(x + 1);
        const int h = std::stoi(rest, &used);
        if (used == rest.size()) return {w, h};
      }
    }
  } catch (const std::exception&) {
  }
  throw InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 640x480");
}

std::optional<ui::PickedEntity> parseHighlight(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  int id = 0;
  try {
    id = colon == std::string::npos ? 0 : std::stoi(text.substr(colon + 1));
  } catch (const std::exception&) {
  }
  if ((kind != "curve" && kind != "surface") || id < 1)
    throw InputError("--highlight " + text + ": expected curve:N or surface:N");
  return ui::PickedEntity{kind == "curve" ? EntityKind::Curve : EntityKind::Surface, id};
}

}  // namespace

int Commands::runRender() {
  ui::RenderOptions options;
  std::tie(options.width, options.height) = parseSize(size_);
  // Text, lines and points grow with pictures larger than a desktop view of 960x720.
  options.pixelScale = ui::exportPixelScale(options.width, options.height, 960, 720);
  options.view = *ui::parseCameraView(view_);
  options.backend = ui::parseRenderBackend(backend_);
  options.highlight = parseHighlight(highlight_);
  options.surfaces = ui::parseSurfaceDisplay(surfaces_).value_or(ui::SurfaceDisplay::Shaded);
  if ((options.backend == ui::RenderBackend::OSMesa) != kOsMesaInProcess) {
    runSibling(kSibling, argc_, argv_, "the " + backend_ + " backend");
  }
#ifndef IASTUDIO_GLVND_RENDERER
  options.osMesaContext = ui::createOsMesaContext;
#endif
  if (colorByRatio_ && !solve_flag_) throw InputError("render: --color-by-f needs --solve");
  const auto [model, base] = modelAndBase();
  for (Id v : hiddenVolumes_) options.hiddenVolumes.insert(model.volume(v).id);
  const Settings settings = settings_.resolve(model.volumes().size(), base);
  const bool surfaceSelected = options.highlight && options.highlight->kind == EntityKind::Surface;
  if (surfaceSelected) (void)model.surface(options.highlight->id);
  if (surfaceSelected || !settings.sweeps.empty() || !emphasizeRow_.empty() || solve_flag_) {
    const ConstraintSystem system = buildConstraintSystem(model, settings);
    if (surfaceSelected)
      options.overlay = ui::makeSurfaceOverlay(model, system.surfaces[options.highlight->id]);
    if (!system.sweeps.empty()) options.sweep = ui::makeSweepOverlay(model, system.sweeps);
    if (solve_flag_) {
      const ModelSolution solution = solveModel(model, system, timeLimit_);
      if (solution.result.x.empty())
        throw InputError("--solve: " + solveStatusName(solution.result.status) + "\n" +
                         solution.result.explanation);
      options.intervals = solution.result.x;
      if (colorByRatio_) options.curveRatios = curveRatios(system, solution.result.x);
    }
    if (!emphasizeRow_.empty())
      for (const Term& t : rowNamed(system, emphasizeRow_).terms)
        options.emphasizedCurves.push_back(t.curve);
  }
  try {
    ui::renderModelToPng(model, options, output_);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("render: ") + e.what());
  }
  std::cout << "wrote " << output_ << " (" << options.width << "x" << options.height << ", "
            << backend_ << ")\n";
  if (reference_.empty()) return 0;
  auto directory = std::filesystem::path(output_).parent_path();
  if (directory.empty()) directory = ".";
  const ui::ImageComparison comparison =
      ui::compareWithBaseline(output_, reference_, threshold_, directory.string());
  (comparison.passed ? std::cout : std::cerr) << comparison.message << "\n";
  return comparison.passed ? 0 : 1;
}

}  // namespace iastudio::cli
