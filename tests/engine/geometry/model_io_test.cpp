// Import of STEP (plain and gzipped) and BREP files, the committed example assets, a real
// assembly, and a clear error for every kind of bad file.

#include <gtest/gtest.h>
#include <zlib.h>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepTools.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pln.hxx>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/merge.h"
#include "iastudio/model_io.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const fs::path dir =
      fs::temp_directory_path() / ("iastudio-import-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

void gzipFile(const fs::path& from, const fs::path& to) {
  const std::string content = readFile(from);
  gzFile out = gzopen(to.c_str(), "wb");
  gzwrite(out, content.data(), static_cast<unsigned>(content.size()));
  gzclose(out);
}

/// The reason part of an ImportError for `path`.
/// TMPDIR set to a folder of this test's own for its lifetime, so counting temporaries is not
/// disturbed by tests running beside it.
class PrivateTemporaries {
 public:
  PrivateTemporaries() : dir_(tempDir() / "tmp") {
    fs::create_directories(dir_);
    const char* old = std::getenv("TMPDIR");
    if (old) old_ = old;
    ::setenv("TMPDIR", dir_.c_str(), 1);
  }
  ~PrivateTemporaries() {
    if (old_)
      ::setenv("TMPDIR", old_->c_str(), 1);
    else
      ::unsetenv("TMPDIR");
  }
  /// Files the importer left in the private folder.
  [[nodiscard]] size_t count() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }

 private:
  fs::path dir_;
  std::optional<std::string> old_;
};

std::string importFailure(const fs::path& path) {
  try {
    (void)importModel(path.string());
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(std::string(e.what()), path.string() + ": " + e.reason());
    return e.reason();
  }
  ADD_FAILURE() << "no ImportError for " << path;
  return {};
}

/// Same topology and geometry, id by id.
void expectSameModel(const Model& a, const Model& b) {
  ASSERT_EQ(a.volumes().size(), b.volumes().size());
  ASSERT_EQ(a.surfaces().size(), b.surfaces().size());
  ASSERT_EQ(a.curves().size(), b.curves().size());
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  for (size_t i = 0; i < a.curves().size(); ++i) {
    EXPECT_LT(norm(a.curves()[i].midpoint - b.curves()[i].midpoint), 1e-6) << "curve " << i + 1;
    EXPECT_LT(norm(a.curves()[i].startPoint - b.curves()[i].startPoint), 1e-6) << "curve " << i + 1;
  }
  for (size_t i = 0; i < a.loops().size(); ++i) EXPECT_EQ(a.loops()[i].uses, b.loops()[i].uses);
  for (size_t i = 0; i < a.surfaces().size(); ++i) {
    EXPECT_NEAR(a.surfaces()[i].area, b.surfaces()[i].area, 1e-6);
    EXPECT_EQ(a.surfaces()[i].volumes, b.surfaces()[i].volumes) << "surface " << i + 1;
  }
}

}  // namespace

TEST(Import, StepRoundTripKeepsIdsGeometryAndOrientation) {
  const fs::path dir = tempDir();
  for (const char* name : {"cam-shaft", "blind-hole-block", "plate-holes-9"}) {
    const Model built = buildExample(name);
    const fs::path file = dir / (std::string(name) + ".step");
    writeStep(built, file.string());
    const Model read = importModel(file.string());
    EXPECT_EQ(read.source(), file.string());
    expectSameModel(built, read);
  }
}

TEST(Import, AFaceOfManyLoopsIsReadWhole) {
  // 251 loops on each cap: past kManyLoops the reader's pairwise wire-intersection checks are
  // off (step_healing.h); every curve, surface and orientation still comes through.
  const fs::path dir = tempDir();
  const Model built = buildExample("plate-holes-250");
  writeStep(built, (dir / "plate-holes-250.step").string());
  const Model read = importModel((dir / "plate-holes-250.step").string());
  expectSameModel(built, read);
  const auto caps = std::count_if(read.surfaces().begin(), read.surfaces().end(),
                                  [](const Surface& s) { return s.loops.size() == 251; });
  EXPECT_EQ(caps, 2);
}

TEST(Import, GzippedStepAndBrepReadTheSame) {
  const fs::path dir = tempDir();
  const Model built = buildExample("through-hole-block");
  writeStep(built, (dir / "block.step").string());
  gzipFile(dir / "block.step", dir / "block.stp.gz");
  expectSameModel(built, importModel((dir / "block.stp.gz").string()));
  writeBrep(built, (dir / "block.brep").string());
  expectSameModel(built, importModel((dir / "block.brep").string()));
  // An unknown extension is accepted when the content says what it is.
  fs::copy_file(dir / "block.step", dir / "block.model", fs::copy_options::overwrite_existing);
  expectSameModel(built, importModel((dir / "block.model").string()));
}

TEST(Import, CommittedAssetsMatchTheBuiltInExamples) {
  for (const ExampleInfo& info : listExamples()) {
    const std::string name = info.name == "plate-holes-N"      ? "plate-holes-4"
                             : info.name == "stacked-blocks-N" ? "stacked-blocks-4"
                                                               : info.name;
    const fs::path asset = fs::path(IASTUDIO_ASSETS_DIR) / (name + ".step");
    ASSERT_TRUE(fs::exists(asset)) << asset;
    // The assemblies' STEP holds their volumes apart (model_io.h): merged after reading.
    const Model read = importModel(asset.string());
    expectSameModel(buildExample(name),
                    read.volumes().size() > 1 ? imprintAndMerge(read).model : read);
  }
}

TEST(Import, As1AssemblyHasItsEighteenSolids) {
  const fs::path as1 = "/usr/share/doc/gmsh-doc/doc/gmsh/demos/boolean/as1-tu-203.stp.gz";
  ASSERT_TRUE(fs::exists(as1)) << "install gmsh-doc (cmake/setup.sh does)";
  const Model model = importModel(as1.string());
  // AS1: 5 solid definitions placed 18 times by the assembly (gmsh 4.8 also counts 18 volumes).
  EXPECT_EQ(model.volumes().size(), 18u);
  EXPECT_EQ(model.surfaces().size(), 160u);
  for (const Volume& v : model.volumes()) EXPECT_FALSE(v.surfaces.empty());
}

TEST(Import, BadFilesAreRefusedWithTheReason) {
  const fs::path dir = tempDir();
  EXPECT_EQ(importFailure(dir / "missing.step"), "file does not exist");
  EXPECT_EQ(importFailure(dir), "not a regular file");

  writeFile(dir / "empty.step", "");
  EXPECT_EQ(importFailure(dir / "empty.step"), "file is empty");
  writeFile(dir / "blank.step", "  \n\n");
  EXPECT_EQ(importFailure(dir / "blank.step"), "file is empty");

  writeFile(dir / "garbage.step", "this is not a CAD model\n\x01\x02\x03");
  EXPECT_EQ(importFailure(dir / "garbage.step"),
            "not a STEP file (it does not start with ISO-10303-21;)");
  writeFile(dir / "garbage.brep", "this is not a CAD model either");
  EXPECT_EQ(importFailure(dir / "garbage.brep"), "not a readable BREP file");
  writeFile(dir / "notes.txt", "hello");
  EXPECT_NE(importFailure(dir / "notes.txt").find("unsupported format"), std::string::npos);

  writeStep(buildExample("l-block"), (dir / "whole.step").string());
  const std::string whole = readFile(dir / "whole.step");
  writeFile(dir / "truncated.step", whole.substr(0, whole.size() / 2));
  EXPECT_EQ(importFailure(dir / "truncated.step"),
            "truncated STEP file (no END-ISO-10303-21; at its end)");

  writeFile(dir / "corrupt.step.gz", "\x1f\x8b\x08\x00garbage-after-a-gzip-magic");
  EXPECT_NE(importFailure(dir / "corrupt.step.gz").find("gzip"), std::string::npos);

  // A face and no solid: nothing to assign intervals to.
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(gp::Origin(), gp::DZ()), 0, 1, 0, 1);
  ASSERT_TRUE(BRepTools::Write(face, (dir / "face.brep").c_str()));
  EXPECT_EQ(importFailure(dir / "face.brep"),
            "the file holds no solid (1 free surfaces); interval assignment needs volumes");
  fs::remove_all(dir);
}

TEST(Import, DegenerateEdgesAreExcludedWithANote) {
  const fs::path dir = tempDir();
  // A cone's apex is a degenerate edge of its lateral face.
  const TopoDS_Shape cone = BRepPrimAPI_MakeCone(1.0, 0.0, 2.0).Shape();
  ASSERT_TRUE(BRepTools::Write(cone, (dir / "cone.brep").c_str()));
  const Model model = importModel((dir / "cone.brep").string());
  EXPECT_EQ(model.surfaces().size(), 2u);  // lateral face and base disk
  EXPECT_EQ(model.curves().size(), 2u);    // base circle and seam; no apex edge
  ASSERT_EQ(model.notes().size(), 1u);
  EXPECT_NE(model.notes()[0].find("degenerate edge at (0, 0, 2) excluded"), std::string::npos)
      << model.notes()[0];
  for (const Curve& c : model.curves()) EXPECT_GT(c.length, 0);
  fs::remove_all(dir);
}

TEST(Import, FlatSplineFacesAreRecognisedAsPlanes) {
  // Debian's gmsh-doc ships a nut exported with every face as a B-spline surface.
  const fs::path nut = "/usr/share/doc/gmsh-doc/doc/gmsh/demos/boolean/component8.step.gz";
  ASSERT_TRUE(fs::exists(nut)) << "install gmsh-doc (cmake/setup.sh does)";
  const Model model = importModel(nut.string());
  int planar = 0, flats = 0;
  for (const Surface& s : model.surfaces()) {
    EXPECT_EQ(s.geometry, "bspline");
    if (!s.planar) continue;
    ++planar;
    EXPECT_NEAR(norm(s.planeNormal), 1, 1e-9);
    // The six hexagon flats: normals across the bore axis (y), 60 degrees apart.
    if (std::abs(s.planeNormal.y) < 1e-6) {
      ++flats;
      const double angle = std::atan2(s.planeNormal.z, s.planeNormal.x) * 180 / M_PI;
      EXPECT_NEAR(std::remainder(angle - 30, 60), 0, 1e-3) << angle;
    }
  }
  EXPECT_EQ(flats, 6);
  EXPECT_EQ(planar, 7);  // and one end face
}

TEST(Import, AMalformedEntityThatCrashesTheStepReaderIsAnErrorAndLeavesNoTemporary) {
  // VECTOR('', #12, 1.): its direction names a point, and OCCT's reader dereferences a null
  // handle (SIGSEGV in StepGeom_Vector::Orientation, found by mutating the assets). The kernel's
  // signal handlers turn it into a failure; the temporary copy is removed on the way out.
  const std::string asset = readFile(fs::path(IASTUDIO_ASSETS_DIR) / "blind-hole-block.step");
  const std::string good = "#29 = VECTOR('',#30,1.);";
  ASSERT_NE(asset.find(good), std::string::npos);
  std::string mutant = asset;
  mutant.replace(mutant.find(good), good.size(), "#29 = VECTOR('',#12,1.);");
  const fs::path file = tempDir() / "vector-direction-is-a-point.step";
  writeFile(file, mutant);
  const PrivateTemporaries temporaries;
  EXPECT_NE(importFailure(file).find("holds no shape the reader could transfer"),
            std::string::npos);
  EXPECT_EQ(temporaries.count(), 0u);
  // The process's own handlers are back: the next good file reads as before.
  EXPECT_EQ(importModel((fs::path(IASTUDIO_ASSETS_DIR) / "blind-hole-block.step").string())
                .volumes()
                .size(),
            1u);
}

TEST(Import, AStepReadPastTheTimeLimitIsStoppedAndTheNextReadWorks) {
  // The reader runs in a child process: past the limit it is killed, the caller gets a clear
  // error naming the file and nothing is left in the temporary folder.
  const fs::path file = tempDir() / "plate-holes-200.step";
  writeStep(buildExample("plate-holes-200"), file.string());
  const PrivateTemporaries temporaries;
  setImportTimeout(0.001);
  const std::string failure = importFailure(file);
  setImportTimeout(kDefaultImportTimeout);
  EXPECT_EQ(failure,
            "the STEP reader did not finish in 0.001 s (stopped; a larger --import-timeout gives "
            "it longer)");
  EXPECT_EQ(temporaries.count(), 0u);
  EXPECT_EQ(importModel(file.string()).curves().size(), 612u);
  EXPECT_EQ(temporaries.count(), 0u);
}

TEST(Import, AStepReadIsStoppedWhenTheCallerCancelsIt) {
  // The GUI's Cancel: the reader child is killed within a poll interval, Cancelled is thrown (not
  // an ImportError: the file is not at fault) and nothing is left in the temporary folder.
  const fs::path file = tempDir() / "plate-holes-300-cancel.step";
  writeStep(buildExample("plate-holes-300"), file.string());
  const PrivateTemporaries temporaries;
  std::atomic<bool> stop{false};
  std::thread canceller([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW((void)importModel(file.string(), &stop), Cancelled);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  canceller.join();
  EXPECT_LT(seconds, 2.0);  // the read itself takes several seconds
  EXPECT_EQ(temporaries.count(), 0u);
  stop = true;  // already set before the read: it does not start its work
  EXPECT_THROW((void)loadModel(file.string(), &stop), Cancelled);
}
