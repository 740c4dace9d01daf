// Whole-file reads (plain or gzipped) and atomic writes (files.h).

#include "iastudio/files.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "iastudio/error.h"

namespace iastudio {

namespace fs = std::filesystem;

std::string readFileMaybeGzipped(const std::string& path, const std::string& what) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path + ": cannot open the " + what);
  std::string content;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof buffer)) > 0)
    content.append(buffer, static_cast<size_t>(n));
  const bool bad = n < 0;
  gzclose(file);
  if (bad) throw InputError(path + ": corrupt gzip data");
  return content;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string pattern = (directory / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  const std::string temporary = name.data();
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::remove(temporary.c_str());
      throw InputError(path + ": cannot write (" + why + ")");
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot write (" + why + ")");
  }
}

}  // namespace iastudio
