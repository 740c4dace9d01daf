// libFuzzer harness: any text as a user constraint row ("c2 + c3 >= c4 + 4") on an 18-curve
// model. Bad text must be an InputError naming the row; anything else is a finding.

#include <cstdint>
#include <string>

#include "iastudio/constraint.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace iastudio;
  static const Model model = buildExample("l-block");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)parseUserConstraint(text, 1, model);
  } catch (const InputError&) {
  }
  return 0;
}
