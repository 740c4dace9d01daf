#include "offscreen_render.h"

#include "iastudio/files.h"

#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "headless_render_window.h"

namespace iastudio::ui {

namespace {

void writePng(vtkRenderWindow* window, const std::string& output) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOn();
  grab->ShouldRerenderOff();
  grab->Update();
  const auto parent = std::filesystem::path(output).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw std::runtime_error("cannot write " + output + ": directory " + parent.string() +
                             " does not exist");
  // Written beside the output and renamed over it: never a truncated PNG (files.h).
  iastudio::PendingFile file(output);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.temporary().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || std::filesystem::file_size(file.temporary()) == 0)
    throw std::runtime_error("cannot write " + output);
  file.commit();
}

}  // namespace

void renderModelToPng(const Model& model, const RenderOptions& options, const std::string& output) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw std::runtime_error("image size must be between 16x16 and 8192x8192");
  std::unique_ptr<HeadlessContext> context;
  vtkSmartPointer<vtkRenderWindow> window;
  switch (options.backend) {
    case RenderBackend::OSMesa:
      if (!options.osMesaContext)
        throw std::runtime_error("the osmesa backend is not available in this process");
      context = options.osMesaContext(options.width, options.height);
      break;
    case RenderBackend::Egl:
      context = createEglContext();
      break;
    case RenderBackend::Glx:
      if (!std::getenv("DISPLAY"))
        throw std::runtime_error(
            "the glx backend needs an X display (DISPLAY is not set); use "
            "osmesa or egl, or run under xvfb-run");
      window = vtkSmartPointer<vtkRenderWindow>::New();
      window->SetOffScreenRendering(1);
      window->SetSize(options.width, options.height);
      break;
  }
  if (context) {
    auto headless = vtkSmartPointer<HeadlessRenderWindow>::New();
    headless->attachToCurrentContext(options.width, options.height);
    window = headless;
  }
  window->SetMultiSamples(0);  // identical pixels on every backend run
  // The caller's model outlives this scene: shared without an owner.
  SceneStyle style;
  style.pixelScale = options.pixelScale;
  ModelScene scene(std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &model), style);
  scene.setHighlight(options.highlight);
  vtkNew<vtkRenderer> renderer;
  scene.addTo(renderer);
  if (options.overlay) scene.setSurfaceOverlay(&*options.overlay);
  if (options.sweep) scene.setSweepOverlay(&*options.sweep);
  if (!options.emphasizedCurves.empty()) scene.setEmphasizedCurves(options.emphasizedCurves);
  if (!options.hiddenVolumes.empty()) scene.setHiddenVolumes(options.hiddenVolumes);
  if (!options.intervals.empty()) scene.setIntervals(&options.intervals);
  if (!options.curveRatios.empty()) scene.setCurveRatios(&options.curveRatios);
  scene.setSurfaceDisplay(options.surfaces);
  window->AddRenderer(renderer);
  if (options.camera)
    applyCameraState(renderer, *options.camera);
  else
    applyCameraView(renderer, options.view, model.boundingBox());
  window->Render();
  writePng(window, output);
  window->RemoveRenderer(renderer);
  window->Finalize();
}

double exportPixelScale(int width, int height, int viewWidth, int viewHeight) {
  if (viewWidth <= 0 || viewHeight <= 0) return 1.0;
  return std::max(1.0, std::min(static_cast<double>(width) / viewWidth,
                                static_cast<double>(height) / viewHeight));
}

}  // namespace iastudio::ui
