// The launch's shader warm-up (ui/scene/shader_warm_up.h): it draws a whole scene once and
// leaves the renderer as it found it.

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "shader_warm_up.h"

namespace iastudio::ui {
namespace {

TEST(ShaderWarmUp, DrawsAWholeSceneOnceAndLeavesTheRendererAsItWas) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(200, 150);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> mine;
  mine->SetMapper(mapper);
  renderer->AddActor(mine);
  renderer->SetBackground(0.2, 0.3, 0.4);
  renderer->GetActiveCamera()->SetPosition(0, 0, 9);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  {
    const ShaderWarmUp warmUp(renderer);
    // The scene's own props beside the renderer's (surfaces, curves, markers, labels, ...).
    EXPECT_GT(renderer->GetViewProps()->GetNumberOfItems(), 10);
    EXPECT_NE(renderer->GetPass(), nullptr);  // the scene's (static_layer_pass.h)
    window->Render();
  }
  ASSERT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 1);
  EXPECT_EQ(renderer->GetViewProps()->GetItemAsObject(0), mine.Get());
  EXPECT_EQ(renderer->GetPass(), nullptr);
  const double* at = renderer->GetActiveCamera()->GetPosition();
  EXPECT_DOUBLE_EQ(at[0], 0);
  EXPECT_DOUBLE_EQ(at[2], 9);
  EXPECT_DOUBLE_EQ(renderer->GetBackground()[2], 0.4);
  EXPECT_FALSE(renderer->GetGradientBackground());
  window->Render();  // and the renderer still draws
}

}  // namespace
}  // namespace iastudio::ui
