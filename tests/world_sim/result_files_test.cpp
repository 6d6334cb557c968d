// The whole-row rule of world_sim/result_files.hpp: a block of rows reaches the file whole or
// not at all, even when the disk stops taking bytes in the middle of it; a partial last row left
// by a kill is cut off when the file is opened again, and by TruncateResults.
#include "world_sim/result_files.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "idl/files/file_write.hpp"
#include "tests/file_size_limit.hpp"

namespace swarm::world_sim {
namespace {

namespace fs = std::filesystem;
using test_support::FileSizeLimit;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Spit(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(BNL_BINARY_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "logs");
  return dir;
}

TEST(CsvAppenderTest, AWriteThatFailsMidwayLeavesNoPartialRow) {
  const fs::path file = FreshDir("test_csv_torn") / "t.csv";
  CsvAppender out(file, "episode,x", false);
  out.Append("0,first\n");
  const std::string before = Slurp(file);
  ASSERT_EQ(out.Size(), before.size());
  {
    // 10 bytes more fit: the 3-row block below is cut short inside its second row.
    const FileSizeLimit limit(before.size() + 10);
    try {
      out.Append("1,aaaaaa\n2,bbbbbb\n3,cccccc\n");
      FAIL() << "the write past the limit succeeded";
    } catch (const runfiles::WriteError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::strerror(EFBIG)), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(Slurp(file), before);  // not one byte of the block stayed
  EXPECT_EQ(out.Size(), before.size());
  out.Append("1,again\n");  // and the file goes on from its last whole row
  EXPECT_EQ(Slurp(file), before + "1,again\n");
}

TEST(CsvAppenderTest, ReopeningToAppendCutsAPartialLastRow) {
  const fs::path dir = FreshDir("test_csv_reopen");
  Spit(dir / "t.csv", "h\n0,a\n1,b");  // a kill -9 in the middle of row 1
  {
    CsvAppender out(dir / "t.csv", "h", true);
    EXPECT_EQ(Slurp(dir / "t.csv"), "h\n0,a\n");
    out.Append("1,c\n");
  }
  EXPECT_EQ(Slurp(dir / "t.csv"), "h\n0,a\n1,c\n");
  Spit(dir / "u.csv", "he");  // not even the whole header: the file starts anew
  { CsvAppender out(dir / "u.csv", "h", true); }
  EXPECT_EQ(Slurp(dir / "u.csv"), "h\n");
}

TEST(CsvAppenderTest, AFileThatCannotBeOpenedNamesItselfAndTheReason) {
  const fs::path file = FreshDir("test_csv_open") / "missing" / "t.csv";
  try {
    CsvAppender out(file, "h", false);
    FAIL() << "opened a file in a missing folder";
  } catch (const runfiles::WriteError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + file.string() + ": " + std::strerror(ENOENT));
  }
}

TEST(TruncateResultsTest, CutsAPartialLastRowAndTheRowsOfLaterEpisodesInPlace) {
  const fs::path dir = FreshDir("test_truncate_torn");
  Spit(dir / "episodes.csv", "header\n0,a\n1,b\n2");  // row 2 cut after its first byte
  Spit(dir / "trajectories.csv", "header\n0,t\n1,t\n1,t\n2,t\n2,");  // episode 2 unfinished
  EXPECT_EQ(NextEpisodeOnDisk(dir, 0), 2);  // the partial "2" is not an episode on disk
  TruncateResults(dir, 2);
  EXPECT_EQ(Slurp(dir / "episodes.csv"), "header\n0,a\n1,b\n");
  EXPECT_EQ(Slurp(dir / "trajectories.csv"), "header\n0,t\n1,t\n1,t\n");
  // A partial row of an episode before the cut goes too: it is not a row.
  Spit(dir / "episodes.csv", "header\n0,a\n1");
  TruncateResults(dir, 5);
  EXPECT_EQ(Slurp(dir / "episodes.csv"), "header\n0,a\n");
}

}  // namespace
}  // namespace swarm::world_sim
