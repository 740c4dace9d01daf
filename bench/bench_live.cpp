// What the GUI's live loop costs, headless: the real scene (ui/scene) drawn by OSMesa into a
// window kept open, over the engine calls the GUI's session makes (ModelSession::prepareModel,
// ModelSession::edit, SolveRunner with the session's SolveCache). Qt's own painting is left out:
// it is the same blit for every model.
//   open:  load -> display triangles -> constraint system -> solve -> scene (with the sweep
//          overlay and the intervals) -> first frame;
//   edit:  a goal edit -> constraint system -> cached re-solve -> intervals on the scene -> frame;
//   orbit: the camera turned 5 degrees -> frame, with the scene the view draws while dragging
//          (ModelScene::setInteracting: markers and node marks left out on large models),
//          then the release's whole frame (untimed), as the view draws it.
// No multisampling, as the view and the CLI draw; the shaders warmed up first, as the view does
// at launch (not counted in open).
// "peak MB" is the process's peak resident size so far: run one model per call for its own.
// Usage: iastudio-bench-live [--edits N] [--size WxH] [--output results.md] MODEL...

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "camera_view.h"
#include "headless_context.h"
#include "headless_render_window.h"
#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"
#include "model_scene.h"
#include "shader_warm_up.h"
#include "static_layer_pass.h"
#include "sweep_overlay.h"
#include "timing.h"

using namespace iastudio;
using bench::median;
using bench::seconds;

namespace {

double peakMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

struct Row {
  std::string spec;
  size_t curves = 0;
  double load = 0, display = 0, constraints = 0, solve = 0, scene = 0, firstFrame = 0;
  double editConstraints = 0, editSolve = 0, editScene = 0, editFrame = 0, editTotal = 0;
  double orbit = 0, megabytes = 0;
  double warmUp = 0;                    // the launch's shader warm-up (shader_warm_up.h)
  size_t fromPicture = 0, redrawn = 0;  // frames of the still picture (static_layer_pass.h)
};

Row measure(const std::string& spec, int edits, int width, int height) {
  Row row;
  row.spec = spec;
  std::shared_ptr<Model> model;
  row.load = seconds([&] { model = std::make_shared<Model>(loadModel(spec)); });
  row.curves = model->curves().size();
  Settings settings;
  for (const SweepSpec& s : intendedSweeps(*model)) settings.sweeps[s.volume] = s;
  row.display = seconds([&] { model->prepareDisplay(); });
  ConstraintSystem system;
  row.constraints = seconds([&] { system = buildConstraintSystem(*model, settings); });
  SolveCache cache;
  ModelSolution solution;
  row.solve = seconds([&] { solution = solveModel(*model, system, 60, &cache); });

  const std::unique_ptr<ui::HeadlessContext> context = ui::createOsMesaContext(width, height);
  auto window = vtkSmartPointer<ui::HeadlessRenderWindow>::New();
  // As the view and the CLI draw (VtkViewWidget, offscreen_render): VTK's default would be
  // 4x multisampling here, a dearer frame than any the GUI draws.
  window->SetMultiSamples(0);
  window->attachToCurrentContext(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  // As the view at launch (VtkViewWidget::paintGL): the shader programs compiled before any
  // model opens.
  row.warmUp = seconds([&] {
    const ui::ShaderWarmUp warmUp(renderer);
    window->Render();
    window->WaitForCompletion();
  });
  std::unique_ptr<ui::ModelScene> scene;
  row.scene = seconds([&] {
    scene = std::make_unique<ui::ModelScene>(model);
    scene->addTo(renderer);
    const ui::SweepOverlay overlay = ui::makeSweepOverlay(*model, system.sweeps);
    scene->setSweepOverlay(&overlay);
    scene->setIntervals(&solution.result.x);
  });
  ui::applyCameraView(renderer, ui::CameraView::Iso, model->boundingBox());
  auto frame = [&] {
    window->Render();
    window->WaitForCompletion();
  };
  row.firstFrame = seconds(frame);
  std::vector<double> build, solve, update, draw, total, orbit;
  const size_t curves = model->curves().size();
  for (int e = 0; e < edits; ++e) {
    // As the curve panel does: one curve's goal 30 % above what it was, curves spread out.
    const Id curve = static_cast<Id>(1 + (static_cast<size_t>(e) * 7919) % curves);
    const Settings previous = settings;
    settings.curves[curve].intervals = std::max(1.0, system.curves[curve].goal * 1.3);
    // As ModelSession::edit: the goals made again when only they change, else a whole build.
    const double b = seconds([&] { system = systemAfterEdit(system, previous, *model, settings); });
    const double s = seconds([&] { solution = solveModel(*model, system, 60, &cache); });
    const double u = seconds([&] { scene->setIntervals(&solution.result.x); });
    const double f = seconds(frame);
    build.push_back(b), solve.push_back(s), update.push_back(u), draw.push_back(f);
    total.push_back(b + s + u + f);
    // A drag step as the view does it: the lighter scene of ModelScene::setInteracting.
    scene->setInteracting(true);
    orbit.push_back(seconds([&] {
      renderer->GetActiveCamera()->Azimuth(5);
      frame();
    }));
    // The release: the view draws the whole scene again (VtkViewWidget's interaction end).
    scene->setInteracting(false);
    frame();
  }
  row.editConstraints = median(build), row.editSolve = median(solve);
  row.editScene = median(update), row.editFrame = median(draw), row.editTotal = median(total);
  row.orbit = median(orbit);
  row.megabytes = peakMegabytes();
  row.fromPicture = scene->pass()->framesFromPicture();
  row.redrawn = scene->pass()->framesRedrawn();
  window->RemoveRenderer(renderer);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The GUI's live loop headless: open to first frame, goal edit to frame, orbit"};
  int edits = 5;
  std::string size = "960x720", output;
  std::vector<std::string> models = {"example:cam-shaft", "example:plate-holes-1000",
                                     "example:plate-holes-3000"};
  app.add_option("--edits", edits, "goal edits (and orbit steps) per model, median")
      ->check(CLI::Range(1, 999));
  app.add_option("--size", size, "frame size WxH");
  app.add_option("--output", output, "write the Markdown table here");
  app.add_option("MODEL", models, "models (files or example:NAME)");
  CLI11_PARSE(app, argc, argv);
  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16) {
    std::cerr << "error: --size " << size << ": expected WxH, at least 16x16\n";
    return 2;
  }
  std::ostringstream table;
  table << "| model | curves | load s | display s | constraints s | solve s | scene s | first "
           "frame s | open total s | edit: constraints s | edit: solve s | edit: scene s | edit: "
           "frame s | edit total s | orbit frame s | peak MB |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
           "---: | ---: | ---: | ---: |\n";
  for (const std::string& spec : models) {
    try {
      const Row r = measure(spec, edits, width, height);
      const double open = r.load + r.display + r.constraints + r.solve + r.scene + r.firstFrame;
      table << "| " << r.spec << " | " << r.curves << " | " << r.load << " | " << r.display << " | "
            << r.constraints << " | " << r.solve << " | " << r.scene << " | " << r.firstFrame
            << " | " << open << " | " << r.editConstraints << " | " << r.editSolve << " | "
            << r.editScene << " | " << r.editFrame << " | " << r.editTotal << " | " << r.orbit
            << " | " << r.megabytes << " |\n";
      std::cerr << spec << ": open " << open << " s, edit " << r.editTotal << " s, orbit "
                << r.orbit << " s; launch warm-up " << r.warmUp
                << " s; frames over the kept picture " << r.fromPicture << ", drawing it again "
                << r.redrawn << "\n";
    } catch (const std::exception& e) {
      std::cerr << spec << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << table.str();
  if (!output.empty()) std::ofstream(output) << table.str();
  return 0;
}
