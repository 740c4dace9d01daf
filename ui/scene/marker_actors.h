#pragma once
// Actors of the scene's markers, shared by its overlays: glyphs copied into one unpickable actor
// coloured by their point scalars.

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

#include "sweep_overlay.h"

class vtkActor;
class vtkAlgorithm;
class vtkUnsignedCharArray;

namespace iastudio::ui {

/// An empty RGB byte array named "colors", for point or cell colours.
[[nodiscard]] vtkSmartPointer<vtkUnsignedCharArray> colorArray();

/// A colour as the bytes of colorArray(); `scale` 255 is the colour itself, less darkens it.
[[nodiscard]] std::array<unsigned char, 3> colorBytes(const Rgb& c, double scale = 255);

/// An unpickable actor drawing a copy of `source`'s output, coloured by its point scalars.
[[nodiscard]] vtkSmartPointer<vtkActor> pointColoredActor(vtkAlgorithm* source);

/// One actor for all the markers, each scaled by its own radius: shaded spheres, or where there
/// are many, sphere impostors (one camera-facing triangle each).
[[nodiscard]] vtkSmartPointer<vtkActor> markerSpheres(const std::vector<SweepMarker>& markers);

}  // namespace iastudio::ui
