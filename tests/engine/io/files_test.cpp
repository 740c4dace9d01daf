// Whole-file reads with limits and atomic writes (iastudio/files.h).

#include "iastudio/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "iastudio/error.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("iastudio-files-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contentOf(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

mode_t modeOf(const fs::path& p) {
  struct stat s {};
  ::stat(p.c_str(), &s);
  return s.st_mode & 07777;
}

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(Files, AnAtomicWriteKeepsTheOldFilesPermissionsAndANewFileGetsTheUmasks) {
  const fs::path dir = freshDirectory("modes");
  const fs::path old = dir / "old.jou";
  writeFileAtomically(old.string(), "first");
  // A new file: 0666 under the umask (022 here gives 0644), not mkstemp's 0600.
  const mode_t mask = ::umask(022);
  writeFileAtomically((dir / "new.jou").string(), "x");
  ::umask(mask);
  EXPECT_EQ(modeOf(dir / "new.jou"), 0644u);
  ::chmod(old.c_str(), 0640);
  writeFileAtomically(old.string(), "second");
  EXPECT_EQ(contentOf(old), "second");
  EXPECT_EQ(modeOf(old), 0640u);
}

TEST(Files, APendingFileThatIsNotCommittedLeavesTheOldFileAndNoLitter) {
  const fs::path dir = freshDirectory("pending");
  const fs::path target = dir / "model.step";
  writeFileAtomically(target.string(), "old");
  {
    PendingFile file(target.string());
    writeWhole(file, "half of a new file");
    EXPECT_EQ(entries(dir), 2u);  // the old file and the temporary beside it
  }                               // an exception on the way would end here too
  EXPECT_EQ(contentOf(target), "old");
  EXPECT_EQ(entries(dir), 1u);
  {
    PendingFile file(target.string());
    writeWhole(file, "new");
    file.commit();
  }
  EXPECT_EQ(contentOf(target), "new");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(Files, AnInputThatInflatesPastTheLimitOrIsNotAFileIsRefusedNamingIt) {
  // A gzip bomb in miniature: 4 MiB of zeros in a few kilobytes, read under a 1 MiB limit.
  const fs::path bomb = freshDirectory("bomb") / "problem.json.gz";
  gzFile out = gzopen(bomb.c_str(), "wb9");
  const std::string zeros(1 << 20, '0');
  for (int k = 0; k < 4; ++k) gzwrite(out, zeros.data(), static_cast<unsigned>(zeros.size()));
  gzclose(out);
  EXPECT_LT(fs::file_size(bomb), 64u << 10);
  try {
    (void)readFileMaybeGzipped(bomb.string(), "problem file", 1 << 20);
    FAIL() << "read past the limit";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              bomb.string() + ": the problem file is larger than 1048576 bytes (inflated)");
  }
  EXPECT_EQ(readFileMaybeGzipped(bomb.string(), "problem file").size(), 4u << 20);
  try {
    (void)readFileMaybeGzipped("/dev/null", "settings file");
    FAIL() << "read a device";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/dev/null: not a regular file (the settings file must be a file)");
  }
}
