#pragma once
// Whole-file reads and atomic writes, shared by every reader and writer of the engine.

#include <string>

namespace iastudio {

/// The whole file, inflated when it is gzipped (plain files pass through unchanged).
/// @throws InputError naming the path and `what` ("problem file") when it cannot be read.
[[nodiscard]] std::string readFileMaybeGzipped(const std::string& path, const std::string& what);

/// Writes to a temporary file beside `path`, flushes it to disk, then renames it over `path`.
/// @throws InputError naming the path when it cannot be written; the old file is then untouched.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace iastudio
