// STEP and BREP reading (plain or gzipped) and STEP writing, with messages that name the file
// and the reason for every failure the user can cause.

// OCC_CATCH_SIGNALS below turns a signal inside the kernel into a Standard_Failure (on Linux it
// is a setjmp that OCCT's signal handler jumps back to); the macro exists only with this defined.
#ifndef OCC_CONVERT_SIGNALS
#define OCC_CONVERT_SIGNALS
#endif

#include <zlib.h>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <OSD.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "geometry/geometry_kernel.h"
#include "geometry/geometry_module.h"
#include "geometry/step_healing.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"

namespace iastudio {

namespace fs = std::filesystem;

namespace {

enum class Format { Step, Brep };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Whole file content; gzip data is inflated (zlib reads plain files through unchanged).
std::string readContent(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw ImportError(path, "cannot open the file for reading");
  std::string content;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file, buffer, sizeof buffer);
    if (n < 0) {
      int code = 0;
      const std::string why = gzerror(file, &code);
      gzclose(file);
      throw ImportError(path, "corrupt gzip data (" + why + ")");
    }
    if (n == 0) break;
    content.append(buffer, static_cast<size_t>(n));
  }
  const int closed = gzclose(file);
  if (closed == Z_BUF_ERROR) throw ImportError(path, "truncated gzip data");
  if (closed != Z_OK) throw ImportError(path, "corrupt gzip data");
  return content;
}

Format formatOf(const std::string& path, const std::string& content) {
  std::string name = lower(fs::path(path).filename().string());
  if (endsWith(name, ".gz")) name.resize(name.size() - 3);
  if (endsWith(name, ".step") || endsWith(name, ".stp")) return Format::Step;
  if (endsWith(name, ".brep") || endsWith(name, ".brp")) return Format::Brep;
  // Unknown extension: recognise the content, else refuse.
  if (content.find("ISO-10303-21") != std::string::npos) return Format::Step;
  if (content.find("CASCADE Topology") != std::string::npos) return Format::Brep;
  throw ImportError(path,
                    "unsupported format (expected STEP .step/.stp or BREP .brep/.brp, "
                    "optionally gzipped)");
}

/// A private temporary copy for the kernel readers, which only read from paths.
class TempFile {
 public:
  TempFile(const std::string& content, const std::string& suffix) {
    std::string pattern = (fs::temp_directory_path() / ("iastudio-XXXXXX" + suffix)).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0)
      throw Error("cannot create a temporary file in " + fs::temp_directory_path().string());
    path_ = name.data();
    const char* data = content.data();
    size_t left = content.size();
    while (left > 0) {
      const ssize_t written = ::write(fd, data, left);
      if (written <= 0) {
        ::close(fd);
        std::remove(path_.c_str());
        throw Error("cannot write the temporary file " + path_);
      }
      data += written;
      left -= static_cast<size_t>(written);
    }
    ::close(fd);
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void checkStepText(const std::string& path, const std::string& content) {
  const size_t start = content.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || content.compare(start, 13, "ISO-10303-21;") != 0)
    throw ImportError(path, "not a STEP file (it does not start with ISO-10303-21;)");
  const size_t tail = content.size() > 4096 ? content.size() - 4096 : 0;
  if (content.find("END-ISO-10303-21;", tail) == std::string::npos)
    throw ImportError(path, "truncated STEP file (no END-ISO-10303-21; at its end)");
  if (content.find("DATA;") == std::string::npos)
    throw ImportError(path, "not a STEP file (no DATA section)");
}

/// OCCT's signal handlers for the length of one read, the process's own ones put back after: a
/// malformed STEP entity (VECTOR('', #12, 1.) naming a point for its direction) makes the STEP
/// reader dereference a null handle, and the SIGSEGV becomes an exception naming the file
/// instead of the end of the process (and of the user's GUI session). Reads are serialised: the
/// handlers are the process's, not the thread's.
class KernelSignals {
 public:
  KernelSignals() : lock_(mutex()) {
    for (size_t i = 0; i < std::size(kSignals); ++i) sigaction(kSignals[i], nullptr, &saved_[i]);
    OSD::SetSignal(Standard_False);  // no floating-point traps, only the fatal signals
  }
  ~KernelSignals() {
    for (size_t i = 0; i < std::size(kSignals); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
  }
  KernelSignals(const KernelSignals&) = delete;
  KernelSignals& operator=(const KernelSignals&) = delete;

 private:
  static constexpr int kSignals[] = {SIGSEGV, SIGBUS,  SIGFPE, SIGILL,  SIGINT,  SIGQUIT,
                                     SIGHUP,  SIGABRT, SIGSYS, SIGTERM, SIGUSR1, SIGUSR2};
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  struct sigaction saved_[std::size(kSignals)];
};

TopoDS_Shape readStep(const std::string& path, const std::string& kernelPath) {
  installLoopAwareHealing();
  STEPControl_Reader reader;
  if (reader.ReadFile(kernelPath.c_str()) != IFSelect_RetDone)
    throw ImportError(path, "the STEP reader could not parse the file");
  if (reader.TransferRoots() == 0 || reader.NbShapes() == 0)
    throw ImportError(path,
                      "the STEP file holds no shape the reader could transfer (malformed or "
                      "unsupported entities)");
  return reader.OneShape();
}

TopoDS_Shape readBrep(const std::string& path, const std::string& kernelPath) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  if (!BRepTools::Read(shape, kernelPath.c_str(), builder) || shape.IsNull())
    throw ImportError(path, "not a readable BREP file");
  return shape;
}

/// Reads in this process, OCCT's failures and fatal signals turned into an ImportError.
TopoDS_Shape readKernelFile(const std::string& path, Format format, const std::string& copy) {
  try {
    const KernelSignals signals;
    OCC_CATCH_SIGNALS
    return format == Format::Step ? readStep(path, copy) : readBrep(path, copy);
  } catch (const Standard_Failure& failure) {
    throw ImportError(
        path, std::string("the geometry kernel failed to read it: ") + failure.GetMessageString());
  }
}

/// Reads a STEP copy in a forked child that hands the shape back as BREP (OCCT's own format, the
/// same shape) and its failure as text through a pipe; the child is killed past the timeout.
TopoDS_Shape readStepIsolated(const std::string& path, const std::string& copy,
                              const std::atomic<bool>* stop) {
  const TempFile result("", ".brep");
  int channel[2];
  if (::pipe(channel) != 0) throw Error("cannot create a pipe to read " + path);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(channel[0]);
    ::close(channel[1]);
    throw Error("cannot start a process to read " + path);
  }
  if (child == 0) {
    ::close(channel[0]);
    std::string failure;
    try {
      const TopoDS_Shape shape = readKernelFile(path, Format::Step, copy);
      if (BRepTools::Write(shape, result.path().c_str())) ::_exit(0);
      failure = "cannot hand the shape back (writing " + result.path() + " failed)";
    } catch (const ImportError& e) {
      failure = e.reason();
    } catch (const std::exception& e) {
      failure = e.what();
    }
    const ssize_t written = ::write(channel[1], failure.data(), failure.size());
    ::_exit(written >= 0 ? 1 : 2);  // no destructors, no atexit: the parent owns the files
  }
  ::close(channel[1]);
  const double limit = importTimeout();
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limit));
  std::string failure;
  int status = 0;
  bool timedOut = false, stopped = false;
  for (;;) {
    pollfd wait{channel[0], POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timedOut = true;
      break;
    }
    if (stop && stop->load()) {
      stopped = true;
      break;
    }
    const int ready = ::poll(&wait, 1, static_cast<int>(std::min<long>(left.count(), 100)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char buffer[4096];
    const ssize_t n = ::read(channel[0], buffer, sizeof buffer);
    if (n > 0) failure.append(buffer, static_cast<size_t>(n));
    if (n == 0) break;  // the child closed its end: it has ended
    if (n < 0 && errno != EINTR) break;
  }
  ::close(channel[0]);
  if (timedOut || stopped) ::kill(child, SIGKILL);
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (stopped) throw Cancelled("reading " + path + " was cancelled");
  std::ostringstream seconds;
  seconds << limit;
  if (timedOut)
    throw ImportError(path, "the STEP reader did not finish in " + seconds.str() +
                                " s (stopped; a larger --import-timeout gives it longer)");
  if (WIFSIGNALED(status))
    throw ImportError(path, std::string("the STEP reader crashed (") +
                                ::strsignal(WTERMSIG(status)) + "); the file is malformed");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ImportError(path, failure.empty() ? "the STEP reader failed" : failure);
  return readKernelFile(path, Format::Brep, result.path());
}

}  // namespace

namespace occt {

Model importModel(const std::string& path, const std::atomic<bool>* stop) {
  silenceKernelMessages();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ImportError(path, "file does not exist");
  if (!fs::is_regular_file(path, ec)) throw ImportError(path, "not a regular file");
  if (fs::file_size(path, ec) == 0) throw ImportError(path, "file is empty");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw ImportError(path, "cannot open the file for reading (permission denied?)");
  }
  const std::string content = readContent(path);
  if (content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ImportError(path, "file is empty");
  const Format format = formatOf(path, content);
  if (format == Format::Step) checkStepText(path, content);

  const TempFile copy(content, format == Format::Step ? ".step" : ".brep");
  // A STEP file is read in a child process (a BREP is OCCT's own format, read directly): a
  // reader that loops or crashes past the signal handlers ends the child, not the GUI.
  TopoDS_Shape shape = format == Format::Step ? readStepIsolated(path, copy.path(), stop)
                                              : readKernelFile(path, format, copy.path());
  TopTools_IndexedMapOfShape solids, faces;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  if (solids.Extent() == 0) {
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    throw ImportError(path, "the file holds no solid (" + std::to_string(faces.Extent()) +
                                " free surfaces); interval assignment needs volumes");
  }
  return ModelBuilder::build(shape, path);
}

Model loadModel(const std::string& spec, const std::atomic<bool>* stop) {
  const std::string prefix = "example:";
  if (spec.rfind(prefix, 0) == 0) return buildExample(spec.substr(prefix.size()));
  return importModel(spec, stop);
}

void writeStep(const Model& model, const PendingFile& file) {
  silenceKernelMessages();
  const std::string& path = file.path();
  if (!model.kernel()) throw Error("cannot write " + path + ": the model has no geometry");
  try {
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    // Solids apart, also for a merged model: OCCT's non-manifold STEP form (shared faces) does
    // not read back as the same solids (4 stacked blocks came back as 1 solid), and other tools
    // read manifold solids. The faces stay imprinted; a merge after reading shares them again.
    Interface_Static::SetIVal("write.step.nonmanifold", 0);
    if (writer.Transfer(model.kernel()->shape, STEPControl_AsIs) != IFSelect_RetDone)
      throw Error("cannot write " + path + ": the STEP writer refused the shape");
    if (writer.Write(file.temporary().c_str()) != IFSelect_RetDone)
      throw Error("cannot write " + path + ": the file could not be written");
  } catch (const Standard_Failure& failure) {
    throw Error("cannot write " + path + ": " + failure.GetMessageString());
  }
}

void writeBrep(const Model& model, const PendingFile& file) {
  const std::string& path = file.path();
  if (!model.kernel()) throw Error("cannot write " + path + ": the model has no geometry");
  try {
    if (!BRepTools::Write(model.kernel()->shape, file.temporary().c_str()))
      throw Error("cannot write " + path + ": the file could not be written");
  } catch (const Standard_Failure& failure) {
    throw Error("cannot write " + path + ": " + failure.GetMessageString());
  }
}

}  // namespace occt

}  // namespace iastudio
