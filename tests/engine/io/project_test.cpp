// Project files: round trip, atomic writes that never leave half a file or overwrite on failure,
// and clear errors for corrupt, newer-version and stale projects.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/project.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("iastudio-project-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string content(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Project, RoundTripKeepsModelHashAndSettings) {
  const fs::path dir = scratch();
  const fs::path step = dir / "block.step";
  writeStep(buildExample("through-hole-block"), step.string());
  Project p;
  p.modelSpec = step.string();
  p.modelHash = contentHash(p.modelSpec);
  EXPECT_EQ(p.modelHash.rfind("crc32:", 0), 0u);
  p.settings.size = 0.4;
  p.settings.curves[3] = {std::nullopt, 8.0, Firmness::Hard, std::nullopt, std::nullopt};
  p.settings.sweeps[1].direction = Vec3{0, 0, -1};
  p.solution = std::vector<long>(15, 3);
  p.camera = ProjectCamera{{4, -3, 2.5}, {0.5, 0.5, 0.5}, {0, 0, 1}, 25};
  const fs::path file = dir / "a.iaproj";
  writeProject(p, file.string());
  const Project back = readProject(file.string());
  EXPECT_EQ(back.modelSpec, p.modelSpec);
  EXPECT_EQ(back.modelHash, p.modelHash);
  EXPECT_EQ(settingsToJson(back.settings), settingsToJson(p.settings));
  EXPECT_EQ(back.solution, p.solution);
  ASSERT_TRUE(back.camera.has_value());
  EXPECT_EQ(back.camera->position, p.camera->position);
  EXPECT_EQ(back.camera->focalPoint, p.camera->focalPoint);
  EXPECT_EQ(back.camera->viewUp, p.camera->viewUp);
  EXPECT_EQ(back.camera->viewAngle, 25);
  EXPECT_EQ(loadProjectModel(back).curves().size(), 15u);
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    files += entry.path().filename().string()[0] == '.';
  EXPECT_EQ(files, 0);
  fs::remove_all(dir);
}

TEST(Project, BadProjectsAreRefusedNamingTheFile) {
  const fs::path dir = scratch();
  const fs::path file = dir / "p.iaproj";
  std::ofstream(file) << "{ half a file";
  EXPECT_NE(failure([&] {
              (void)readProject(file.string());
            }).find("p.iaproj: not a project file (not valid JSON"),
            std::string::npos);
  std::ofstream(file)
      << R"({"format": "iastudio-project/2", "model": {"spec": "example:l-block", "hash": "example"}})";
  EXPECT_EQ(
      failure([&] { (void)readProject(file.string()); }),
      file.string() +
          ": written by a newer IA Studio (iastudio-project/2; this one reads iastudio-project/1)");
  std::ofstream(file)
      << R"({"format": "iastudio-project/1", "model": {"spec": "example:l-block", "hash": "example"},
                           "settings": {"curves": {"2": {"lo": 4, "hi": 1}}}})";
  EXPECT_EQ(readProject(file.string()).settings.curves.at(2).lo, 4);  // parsed; validated when used
  std::ofstream(file)
      << R"({"format": "iastudio-project/1", "model": {"spec": "example:l-block", "hash": "example"},
                           "settings": {"curves": {"2": {"firmness": "rigid"}}}})";
  EXPECT_NE(failure([&] { (void)readProject(file.string()); }).find("unknown firmness 'rigid'"),
            std::string::npos);
  EXPECT_EQ(failure([&] { (void)readProject((dir / "missing.iaproj").string()); }),
            (dir / "missing.iaproj").string() + ": cannot open the project file");
  // A camera that cannot be put back is refused naming its field.
  const std::string head =
      R"({"format": "iastudio-project/1", "model": {"spec": "example:l-block", "hash": "example"},
          "camera": )";
  const std::pair<const char*, const char*> cameras[] = {
      {R"({"position": [1, 2], "focal_point": [0, 0, 0], "view_up": [0, 0, 1]})",
       "camera.position: expected [x, y, z]"},
      {R"({"position": [1, 2, 3], "focal_point": [0, "a", 0], "view_up": [0, 0, 1]})",
       "camera.focal_point: expected finite numbers"},
      {R"({"position": [1, 2, 3], "focal_point": [1, 2, 3], "view_up": [0, 0, 1]})",
       "camera: position and focal_point are the same point"},
      {R"({"position": [1, 2, 3], "focal_point": [0, 0, 0], "view_up": [0, 0, 0]})",
       "camera.view_up: expected a direction"},
      {R"({"position": [1, 2, 3], "focal_point": [0, 0, 0], "view_up": [0, 0, 1],
           "view_angle": 0})",
       "camera.view_angle: expected degrees between 0 and 180"},
      {R"([1, 2, 3])", "camera: expected {"}};
  for (const auto& [camera, message] : cameras) {
    std::ofstream(file) << head << camera << "}";
    EXPECT_NE(failure([&] { (void)readProject(file.string()); }).find(message), std::string::npos)
        << camera;
  }
  std::ofstream(file)
      << head << R"({"position": [1, 2, 3], "focal_point": [0, 0, 0], "view_up": [0, 0, 1]})"
      << "}";
  EXPECT_EQ(readProject(file.string()).camera->viewAngle, 30);  // the default when left out
  fs::remove_all(dir);
}

TEST(Project, AChangedOrMissingModelIsReportedNotApplied) {
  const fs::path dir = scratch();
  const fs::path step = dir / "part.step";
  writeStep(buildExample("l-block"), step.string());
  Project p{step.string(), contentHash(step.string()), false, {}, {}, std::nullopt};
  writeStep(buildExample("through-hole-block"), step.string());  // someone edits the part
  const std::string changed = failure([&] { (void)loadProjectModel(p); });
  EXPECT_NE(changed.find("part.step: changed since the project was saved"), std::string::npos)
      << changed;
  fs::remove(step);
  EXPECT_EQ(failure([&] { (void)loadProjectModel(p); }),
            step.string() + ": the project's model file is missing");
  fs::remove_all(dir);
}

TEST(Project, AFailedWriteLeavesTheOldFileAndNoLitter) {
  const fs::path dir = scratch();
  // The target is a non-empty directory: the rename fails, nothing is replaced or left behind.
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");
  EXPECT_NE(failure([&] {
              writeFileAtomically(target.string(), "new");
            }).find(target.string() + ": cannot write"),
            std::string::npos);
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  int litter = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    litter += entry.path().filename().string()[0] == '.';
  EXPECT_EQ(litter, 0);
  // A path under a file cannot be written at all.
  const fs::path file = dir / "plain";
  std::ofstream(file) << "old";
  EXPECT_NE(failure([&] {
              writeFileAtomically((file / "x.iaproj").string(), "new");
            }).find("cannot write"),
            std::string::npos);
  EXPECT_EQ(content(file), "old");
  writeFileAtomically(file.string(), "new");
  EXPECT_EQ(content(file), "new");
  fs::remove_all(dir);
}

TEST(Project, AMergedProjectLoadsItsModelMergedAgain) {
  const fs::path dir = scratch();
  const std::string boxes = (fs::path(IASTUDIO_DATA_DIR) / "two-touching-boxes.step").string();
  Project p{boxes, contentHash(boxes), true, {}, {}, std::nullopt};
  const fs::path file = dir / "merged.iaproj";
  writeProject(p, file.string());
  EXPECT_NE(content(file).find("\"merge\": true"), std::string::npos);
  const Project read = readProject(file.string());
  EXPECT_TRUE(read.merge);
  const Model model = loadProjectModel(read);
  EXPECT_EQ(model.surfaces().size(), 11u);  // 12 apart, the touching pair one surface
  // Without the flag the file's volumes stay apart, and a wrong value is refused.
  p.merge = false;
  writeProject(p, file.string());
  EXPECT_EQ(content(file).find("merge"), std::string::npos);
  EXPECT_EQ(loadProjectModel(readProject(file.string())).surfaces().size(), 12u);
  std::ofstream(file) << R"({"format": "iastudio-project/1",
                           "model": {"spec": "example:l-block", "hash": "example", "merge": 1}})";
  EXPECT_EQ(failure([&] { (void)readProject(file.string()); }),
            file.string() + ": model.merge: expected true or false");
  fs::remove_all(dir);
}
