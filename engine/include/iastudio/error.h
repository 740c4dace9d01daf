#pragma once
// Exceptions thrown by the engine. Every message names the entity or file it is about,
// so the CLI can print it as is and the GUI can show it in its error panel.

#include <stdexcept>
#include <string>

namespace iastudio {

/// Root of every engine exception.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user's input is wrong: a missing, empty, corrupt or unsupported file, an unknown example,
/// an id out of range. The CLI maps it to exit code 1.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A model file could not be read. The message starts with the file name and says why.
class ImportError : public InputError {
 public:
  ImportError(const std::string& file, const std::string& reason)
      : InputError(file + ": " + reason), file_(file), reason_(reason) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

/// The caller asked for the work to stop (the GUI's Cancel) before it finished.
class Cancelled : public Error {
 public:
  using Error::Error;
};

/// A geometric kernel operation failed on valid input (a bug or a kernel limitation).
class GeometryError : public Error {
 public:
  using Error::Error;
};

}  // namespace iastudio
