// The lookup of the project's own files (cli/data_path.hpp) in a build tree and in an install
// prefix, on a made-up folder tree (no real executable is involved: exe_dir is passed in).
#include "cli/data_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarm::cli {
namespace {

namespace fs = std::filesystem;

class DataPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bnl_data_path_" + std::to_string(getpid()));
    fs::remove_all(root_);
    // An install prefix and a source tree with a build folder.
    Touch(root_ / "prefix" / "share" / "bnl-swarm" / "configs" / "only_installed.yaml");
    Touch(root_ / "prefix" / "share" / "bnl-swarm" / "configs" / "both.yaml");
    fs::create_directories(root_ / "prefix" / "bin");
    Touch(root_ / "src" / "configs" / "only_source.yaml");
    fs::create_directories(root_ / "src" / "build" / "bin");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void Touch(const fs::path& file) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "x\n";
  }

  fs::path root_;
};

TEST_F(DataPathTest, ARelativePathMissingHereIsTheInstalledFile) {
  const fs::path bin = root_ / "prefix" / "bin";
  EXPECT_EQ(ResolveDataPath("configs/only_installed.yaml", bin),
            root_ / "prefix" / "share" / "bnl-swarm" / "configs" / "only_installed.yaml");
  EXPECT_EQ(FindProjectFile("configs/only_installed.yaml", bin),
            root_ / "prefix" / "share" / "bnl-swarm" / "configs" / "only_installed.yaml");
}

TEST_F(DataPathTest, ABuildTreeFindsItsSourceTree) {
  const fs::path bin = root_ / "src" / "build" / "bin";
  EXPECT_EQ(ResolveDataPath("configs/only_source.yaml", bin),
            root_ / "src" / "configs" / "only_source.yaml");
}

TEST_F(DataPathTest, TheInstallPrefixComesBeforeTheFolderAboveIt) {
  // prefix/bin/../.. is root_, which holds no configs/both.yaml; put one there to compete.
  Touch(root_ / "configs" / "both.yaml");
  EXPECT_EQ(ResolveDataPath("configs/both.yaml", root_ / "prefix" / "bin"),
            root_ / "prefix" / "share" / "bnl-swarm" / "configs" / "both.yaml");
}

TEST_F(DataPathTest, ExistingAbsoluteEmptyAndUnknownPathsStayAsGiven) {
  const fs::path bin = root_ / "prefix" / "bin";
  const fs::path here = fs::current_path();
  fs::current_path(root_ / "src");  // configs/only_source.yaml exists in the current folder
  EXPECT_EQ(ResolveDataPath("configs/only_source.yaml", bin), fs::path("configs/only_source.yaml"));
  fs::current_path(here);
  const fs::path absolute = root_ / "nowhere" / "only_installed.yaml";
  EXPECT_EQ(ResolveDataPath(absolute, bin), absolute);
  EXPECT_EQ(ResolveDataPath("", bin), fs::path());
  EXPECT_EQ(ResolveDataPath("configs/missing.yaml", bin), fs::path("configs/missing.yaml"));
  EXPECT_TRUE(FindProjectFile("configs/missing.yaml", bin).empty());
}

TEST_F(DataPathTest, TheRunningTestFindsItsOwnSourceTree) {
  // This test binary lives in <build>/bin of the source tree it was built from.
  const fs::path found = FindProjectFile("cli/data_path.hpp", ExecutableDir());
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(fs::equivalent(found, fs::path(BNL_SOURCE_DIR) / "cli" / "data_path.hpp"));
}

}  // namespace
}  // namespace swarm::cli
