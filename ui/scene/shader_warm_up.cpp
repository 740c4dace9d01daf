#include "shader_warm_up.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <set>
#include <vector>

#include "camera_view.h"
#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"
#include "model_scene.h"
#include "sweep_overlay.h"

namespace iastudio::ui {

struct ShaderWarmUp::State {
  vtkRenderer* renderer = nullptr;
  vtkNew<vtkCamera> camera;
  vtkSmartPointer<vtkRenderPass> pass;
  std::array<double, 3> background{}, background2{};
  bool gradient = false;
  std::unique_ptr<ModelScene> scene;
  std::vector<vtkSmartPointer<vtkProp>> added;
};

namespace {
std::set<vtkProp*> propsOf(vtkRenderer* renderer) {
  std::set<vtkProp*> props;
  vtkPropCollection* all = renderer->GetViewProps();
  all->InitTraversal();
  while (vtkProp* p = all->GetNextProp()) props.insert(p);
  return props;
}
}  // namespace

ShaderWarmUp::ShaderWarmUp(vtkRenderer* renderer) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.renderer = renderer;
  s.camera->DeepCopy(renderer->GetActiveCamera());
  s.pass = renderer->GetPass();
  renderer->GetBackground(s.background.data());
  renderer->GetBackground2(s.background2.data());
  s.gradient = renderer->GetGradientBackground();
  const std::set<vtkProp*> before = propsOf(renderer);
  auto model = std::make_shared<Model>(loadModel("example:cam-shaft"));
  Settings settings;
  for (const SweepSpec& sweep : intendedSweeps(*model)) settings.sweeps[sweep.volume] = sweep;
  const ConstraintSystem system = buildConstraintSystem(*model, settings);
  const std::vector<long> intervals = solveModel(*model, system, 10).result.x;
  SweepOverlay overlay = makeSweepOverlay(*model, system.sweeps);
  // Past 200 markers the scene draws impostors instead of spheres (marker_actors.h).
  const std::vector<SweepMarker> loops = overlay.subVertices;
  while (!loops.empty() && overlay.subVertices.size() <= 200)
    overlay.subVertices.insert(overlay.subVertices.end(), loops.begin(), loops.end());
  s.scene = std::make_unique<ModelScene>(model);
  s.scene->addTo(renderer);
  s.scene->setSweepOverlay(&overlay);
  s.scene->setIntervals(&intervals);
  applyCameraView(renderer, CameraView::Iso, model->boundingBox());
  for (vtkProp* p : propsOf(renderer))
    if (!before.count(p)) s.added.emplace_back(p);
}

ShaderWarmUp::~ShaderWarmUp() {
  State& s = *state_;
  for (const vtkSmartPointer<vtkProp>& p : s.added) s.renderer->RemoveViewProp(p);
  s.renderer->GetActiveCamera()->DeepCopy(s.camera);
  s.renderer->SetPass(s.pass);
  s.renderer->SetBackground(s.background.data());
  s.renderer->SetBackground2(s.background2.data());
  s.renderer->SetGradientBackground(s.gradient);
}

}  // namespace iastudio::ui
