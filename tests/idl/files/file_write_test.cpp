// idl/files/file_write.hpp: a small file is replaced whole or not at all, and a failure names
// the file and the system's reason.
#include "idl/files/file_write.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/file_size_limit.hpp"

namespace swarm::runfiles {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(BNL_BINARY_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(WriteFileAtomicallyTest, ReplacesTheFileWhole) {
  const fs::path dir = FreshDir("test_atomic_write_ok");
  WriteFileAtomically(dir / "m.json", "old\n");
  WriteFileAtomically(dir / "m.json", "new\n");
  EXPECT_EQ(Slurp(dir / "m.json"), "new\n");
  EXPECT_FALSE(fs::exists(dir / "m.json.tmp"));
}

TEST(WriteFileAtomicallyTest, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = FreshDir("test_atomic_write_fails");
  WriteFileAtomically(dir / "m.json", "old\n");
  {
    const test_support::FileSizeLimit limit(2);  // the new text is cut short after 2 bytes
    try {
      WriteFileAtomically(dir / "m.json", "new and longer\n");
      FAIL() << "the write past the limit succeeded";
    } catch (const WriteError& e) {
      // The file, the system's reason and the step that failed.
      EXPECT_EQ(std::string(e.what()), "cannot write " + (dir / "m.json").string() + ": " +
                                           std::strerror(EFBIG) + " (writing " +
                                           (dir / "m.json.tmp").string() + ")");
    }
  }
  EXPECT_EQ(Slurp(dir / "m.json"), "old\n");
  EXPECT_FALSE(fs::exists(dir / "m.json.tmp"));
}

}  // namespace
}  // namespace swarm::runfiles
