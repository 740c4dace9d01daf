#include "cubit_benchmarks.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <nlohmann/json.hpp>

namespace iastudio::test {

const std::filesystem::path kBenchmarks = IASTUDIO_BENCHMARKS_DIR;

std::vector<long> iiaSolution(const std::string& name) {
  const std::filesystem::path path = kBenchmarks / "iia-solutions" / (name + ".json.gz");
  gzFile file = gzopen(path.c_str(), "rb");
  EXPECT_NE(file, nullptr) << path;
  if (!file) return {};
  std::string text;
  char buffer[4096];
  for (int n; (n = gzread(file, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<size_t>(n));
  gzclose(file);
  return nlohmann::json::parse(text).get<std::vector<long>>();
}

}  // namespace iastudio::test
