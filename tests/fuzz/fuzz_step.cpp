// libFuzzer harness: any bytes as a STEP file, read through the real import path (a child process
// with a time limit, the shape handed back as BREP, the topology built). OpenCASCADE's own
// crashes and loops on malformed STEP end in the child; here they must come back as an
// ImportError naming the file, with no temporary file left and this process unharmed.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "iastudio/error.h"
#include "iastudio/model_io.h"

namespace {
/// The input's file, removed when the fuzzer ends.
struct InputFile {
  std::string path = (std::filesystem::temp_directory_path() /
                      ("iastudio-fuzz-" + std::to_string(::getpid()) + ".step"))
                         .string();
  InputFile() { iastudio::setImportTimeout(5); }
  ~InputFile() { std::remove(path.c_str()); }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace iastudio;
  static const InputFile input;
  const std::string& path = input.path;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)importModel(path);
  } catch (const InputError&) {
  }
  return 0;
}
