// libFuzzer harness: any bytes as a project file (its model reference, settings and last
// solution). Bad input must be an InputError; anything else is a finding.

#include <cstdint>
#include <string>

#include "iastudio/error.h"
#include "iastudio/project.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace iastudio;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Project project = parseProject(text, "fuzz input");
    (void)projectToJson(project);
  } catch (const InputError&) {
  }
  return 0;
}
