// libFuzzer harness: any bytes as a settings file, applied to the L-block (sizes, schemes,
// vertex types, sweeps, user rows). Bad input must be an InputError; a crash, a hang, another
// exception or a sanitizer report is a finding.

#include <cstdint>
#include <string>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace iastudio;
  static const Model model = buildExample("l-block");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Settings settings = parseSettingsJson(text, "fuzz input");
    (void)buildConstraintSystem(model, settings);
  } catch (const InputError&) {
  }
  return 0;
}
