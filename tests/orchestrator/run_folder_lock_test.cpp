// The run-folder lock: taken once, refused to a second taker naming the holder's pid, probing
// without `create` creates nothing, and the kernel releases it when the holder is killed.
#include "orchestrator/run_folder_lock.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

class RunFolderLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "bnl-folder-lock-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string LockFileText() const {
    std::ifstream in(dir_ / kRunFolderLockName);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

TEST_F(RunFolderLockTest, WithoutCreateNothingIsCreatedAndNothingHeld) {
  RunFolderLock lock;
  lock.Take(dir_, /*create=*/false);  // an existing folder without a lock file
  EXPECT_FALSE(lock.Held());
  EXPECT_TRUE(fs::is_empty(dir_));
  lock.Take(dir_ / "missing", /*create=*/false);
  EXPECT_FALSE(lock.Held());
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  std::ofstream(dir_ / "file") << "x";
  lock.Take(dir_ / "file", /*create=*/false);  // a path that is no folder
  EXPECT_FALSE(lock.Held());
}

TEST_F(RunFolderLockTest, SecondTakerIsRefusedWithTheHoldersPidUntilTheHolderLetsGo) {
  auto first = std::make_unique<RunFolderLock>();
  first->Take(dir_, /*create=*/true);
  ASSERT_TRUE(first->Held());
  EXPECT_EQ(LockFileText(), std::to_string(getpid()) + "\n");
  first->Take(dir_, /*create=*/true);  // holding it already: nothing changes
  EXPECT_THROW(first->Take(dir_ / "other", /*create=*/true), std::logic_error);

  for (const bool create : {false, true}) {
    RunFolderLock second;
    try {
      second.Take(dir_, create);
      ADD_FAILURE() << "the second lock was granted (create " << create << ")";
    } catch (const RunFolderBusy& e) {
      EXPECT_EQ(e.Holder(), getpid());
      EXPECT_NE(std::string(e.what()).find(std::to_string(getpid())), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(second.Held());
  }
  first.reset();
  RunFolderLock second;
  second.Take(dir_, /*create=*/false);
  EXPECT_TRUE(second.Held());
}

TEST_F(RunFolderLockTest, KillNineOfTheHolderReleasesTheLock) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RunFolderLock lock;
    lock.Take(dir_, /*create=*/true);
    const char byte = 'x';
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  close(ready[0]);
  RunFolderLock mine;
  try {
    mine.Take(dir_, /*create=*/false);
    ADD_FAILURE() << "the lock of a live holder was granted";
  } catch (const RunFolderBusy& e) {
    EXPECT_EQ(e.Holder(), child);
  }
  ASSERT_EQ(kill(child, SIGKILL), 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  mine.Take(dir_, /*create=*/false);
  EXPECT_TRUE(mine.Held());
  EXPECT_EQ(LockFileText(), std::to_string(getpid()) + "\n");
}

}  // namespace
}  // namespace swarm::orchestrator
