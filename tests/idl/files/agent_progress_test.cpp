// The progress file of an agent process (idl/files/agent_progress.hpp): what the beacon stores
// the reader reads, a new beacon empties the file, and a beacon that cannot be made says why.
#include "idl/files/agent_progress.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>

namespace swarm::runfiles {
namespace {

namespace fs = std::filesystem;

fs::path TempFile(const char* name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bnl_agent_progress_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(AgentProgressTest, TheReaderSeesEveryAnswerAtOnce) {
  const fs::path path = TempFile("agent_1.progress");
  ProgressBeacon beacon(path);
  ASSERT_EQ(beacon.Error(), "");
  EXPECT_EQ(ReadProgress(path), std::nullopt);  // nothing answered yet
  beacon.Answered({0, 0});
  EXPECT_EQ(ReadProgress(path), (TickPosition{0, 0}));
  beacon.Answered({41, 2999});
  EXPECT_EQ(ReadProgress(path), (TickPosition{41, 2999}));
}

TEST(AgentProgressTest, ANewBeaconEmptiesTheFile) {
  // A restarted process must not look as if it had answered its predecessor's tick.
  const fs::path path = TempFile("agent_2.progress");
  {
    ProgressBeacon old(path);
    old.Answered({3, 7});
  }
  EXPECT_EQ(ReadProgress(path), (TickPosition{3, 7}));
  ProgressBeacon fresh(path);
  EXPECT_EQ(ReadProgress(path), std::nullopt);
}

TEST(AgentProgressTest, ABeaconThatCannotBeMadeSaysWhyAndDoesNothing) {
  const fs::path path = TempFile("no_such_folder") / "agent_3.progress";
  ProgressBeacon beacon(path);
  EXPECT_NE(beacon.Error().find("cannot write " + path.string() + ": No such file or directory"),
            std::string::npos)
      << beacon.Error();
  beacon.Answered({1, 1});
  EXPECT_EQ(ReadProgress(path), std::nullopt);
  EXPECT_EQ(ReadProgress(TempFile("never_written.progress")), std::nullopt);
}

}  // namespace
}  // namespace swarm::runfiles
