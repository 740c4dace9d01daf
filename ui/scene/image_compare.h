#pragma once
// Image regression comparison through VTK's vtkTesting (thresholded error, not GetError()).

#include <string>

namespace iastudio::ui {

struct ImageComparison {
  bool passed = false;
  double error = 0;     ///< vtkTesting's thresholded image error (0 for identical images)
  std::string message;  ///< one line for the user
};

/// Compares the PNG `actual` with `baseline`. A missing baseline fails, saying where the actual
/// image is so it can be reviewed and copied there. Difference images go to `outputDirectory`.
[[nodiscard]] ImageComparison compareWithBaseline(const std::string& actual,
                                                  const std::string& baseline, double threshold,
                                                  const std::string& outputDirectory);

}  // namespace iastudio::ui
