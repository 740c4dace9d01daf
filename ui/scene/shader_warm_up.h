#pragma once
// The first frame of a model on software GL spent about 100 ms compiling shader programs
// (plate-holes-1000: 0.27 s, 0.17 s with them compiled), on the GUI thread while the model
// opens. VTK keeps compiled programs per window, keyed by their source: drawing a small
// built-in model once with every kind of prop the scene makes, at launch, leaves the programs a
// model's first frame needs compiled before any model opens.

#include <memory>

class vtkRenderer;

namespace iastudio::ui {

/// Draws, while it lives, a small built-in model in `renderer` with its sweep overlay, its
/// intervals and counts and more than 200 markers (drawn as impostors, as large models draw
/// theirs): render the window once meanwhile. Gone with it: its props (the renderer's others
/// stay); the renderer's camera, background and pass are as they were.
class ShaderWarmUp {
 public:
  explicit ShaderWarmUp(vtkRenderer* renderer);
  ~ShaderWarmUp();
  ShaderWarmUp(const ShaderWarmUp&) = delete;
  ShaderWarmUp& operator=(const ShaderWarmUp&) = delete;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace iastudio::ui
