#pragma once
// Whole-file reads and atomic writes, shared by every reader and writer of the engine.

#include <cstddef>
#include <string>
#include <utility>

namespace iastudio {

/// Inputs larger than this (after inflation) are refused: a 3 MB gzip bomb inflates to 3 GiB.
constexpr size_t kLargestInputBytes = size_t{1} << 30;

/// A path's extension in lower case, with its dot (".step" for "Part.STEP"; "" for none).
[[nodiscard]] std::string lowerExtension(const std::string& path);

/// The whole file, inflated when it is gzipped (plain files pass through unchanged).
/// @throws InputError naming the path and `what` ("problem file") when it cannot be read, is not
/// a regular file (a device, a FIFO) or inflates past `limit` bytes.
[[nodiscard]] std::string readFileMaybeGzipped(const std::string& path, const std::string& what,
                                               size_t limit = kLargestInputBytes);

/// A file written whole or not at all: a temporary beside `path` (the old file's permissions, or
/// a new file's under the umask) for a writer that takes a file name (the STEP writer, a PNG
/// writer), renamed over `path` by commit() after it is flushed to disk; removed when the object
/// goes without a commit (an exception, a failed writer). A reader of `path`, or a process
/// killed at any point, sees the old file or the new one, never part of one.
class PendingFile {
 public:
  /// @throws InputError naming `path` when no file can be made beside it.
  explicit PendingFile(std::string path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& temporary() const { return temporary_; }
  /// Flushes the temporary to disk (call it for each of a pair before committing either; the
  /// file must not be written after).
  void flush() const;
  /// Flushes and renames the temporary over `path`. @throws InputError naming `path`.
  void commit();

 private:
  std::string path_, temporary_;
  mutable bool flushed_ = false;  ///< commit() after flush() does not sync a second time
  bool committed_ = false;
};

/// Writes `content` into the file's temporary. @throws InputError naming the file's path.
void writeWhole(const PendingFile& file, const std::string& content);

/// Writes to a temporary file beside `path`, flushes it to disk, then renames it over `path`.
/// @throws InputError naming the path when it cannot be written; the old file is then untouched.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace iastudio
