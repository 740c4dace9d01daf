// Whole-file reads (plain or gzipped) and atomic writes (files.h).

#include "iastudio/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "iastudio/error.h"

namespace iastudio {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string readFileMaybeGzipped(const std::string& path, const std::string& what, size_t limit) {
  // A device or a FIFO would block the open or never end (/dev/zero): refused before opening.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!ec && fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(path + ": not a regular file (the " + what + " must be a file)");
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path + ": cannot open the " + what);
  std::string content;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof buffer)) > 0) {
    content.append(buffer, static_cast<size_t>(n));
    if (content.size() > limit) {
      gzclose(file);
      throw InputError(path + ": the " + what + " is larger than " + std::to_string(limit) +
                       " bytes (inflated)");
    }
  }
  const bool bad = n < 0;
  gzclose(file);
  if (bad) throw InputError(path + ": corrupt gzip data");
  return content;
}

namespace {

/// The permissions a new file gets from open(..., 0666): the process's umask, read without
/// changing it where /proc tells it (umask() itself can only be read by setting it).
mode_t newFileMode() {
  FILE* status = std::fopen("/proc/self/status", "r");
  unsigned mask = 022;
  if (status) {
    char line[256];
    while (std::fgets(line, sizeof line, status))
      if (std::sscanf(line, "Umask: %o", &mask) == 1) break;
    std::fclose(status);
  }
  return static_cast<mode_t>(0666 & ~mask);
}

[[noreturn]] void cannotWrite(const std::string& path, const std::string& why) {
  throw InputError(path + ": cannot write (" + why + ")");
}

}  // namespace

PendingFile::PendingFile(std::string path) : path_(std::move(path)) {
  const fs::path target(path_);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string pattern = (directory / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) cannotWrite(path_, std::strerror(errno));
  temporary_ = name.data();
  // The old file's permissions, or a new file's: mkstemp's 0600 would hide an export from others.
  struct stat old {};
  const mode_t mode = ::stat(path_.c_str(), &old) == 0 ? (old.st_mode & 07777) : newFileMode();
  const bool moded = ::fchmod(fd, mode) == 0;
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!moded) {
    std::remove(temporary_.c_str());
    cannotWrite(path_, why);
  }
}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(temporary_.c_str());
}

void PendingFile::flush() const {
  if (flushed_) return;
  const int fd = ::open(temporary_.c_str(), O_RDONLY);
  if (fd < 0) cannotWrite(path_, std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!synced) cannotWrite(path_, why);
  flushed_ = true;
}

void PendingFile::commit() {
  flush();
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) cannotWrite(path_, std::strerror(errno));
  committed_ = true;
}

void writeWhole(const PendingFile& file, const std::string& content) {
  const std::string& path = file.path();
  const int fd = ::open(file.temporary().c_str(), O_WRONLY | O_TRUNC);
  if (fd < 0) cannotWrite(path, std::strerror(errno));
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      cannotWrite(path, why);
    }
    written += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) cannotWrite(path, std::strerror(errno));
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  PendingFile file(path);
  writeWhole(file, content);
  file.commit();
}

}  // namespace iastudio
