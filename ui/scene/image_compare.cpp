#include "image_compare.h"

#include <vtkNew.h>
#include <vtkTesting.h>

#include <filesystem>
#include <regex>
#include <sstream>

namespace iastudio::ui {

ImageComparison compareWithBaseline(const std::string& actual, const std::string& baseline,
                                    double threshold, const std::string& outputDirectory) {
  ImageComparison result;
  if (!std::filesystem::exists(baseline)) {
    result.message = "no baseline at " + baseline + "; the actual image is " + actual +
                     " (review it, then copy it there to accept it)";
    return result;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(outputDirectory.c_str());
  std::ostringstream log;
  const int status = testing->RegressionTest(actual, threshold, log);
  const std::string text = log.str();
  std::smatch match;
  static const std::regex errorValue(R"(name="ImageError"[^>]*>\s*([-+0-9.eE]+))");
  if (std::regex_search(text, match, errorValue)) result.error = std::stod(match[1].str());
  result.passed = status == vtkTesting::PASSED;
  std::ostringstream message;
  message << (result.passed ? "image matches " : "image differs from ") << baseline << " (error "
          << result.error << ", threshold " << threshold << ")";
  if (!result.passed && text.find("Image sizes do not match") != std::string::npos)
    message << ": image sizes differ";
  if (!result.passed) message << "; difference images are in " << outputDirectory;
  result.message = message.str();
  return result;
}

}  // namespace iastudio::ui
