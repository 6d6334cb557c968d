#include "run_equality.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "process_runner.hpp"

namespace swarm::integration {

void ExpectSameResults(const std::string& a, const std::string& b, const std::string& what) {
  namespace fs = std::filesystem;
  for (const char* f : {"/episodes.csv", "/trajectories.csv"}) {
    const std::string x = ReadFile(a + f);
    EXPECT_FALSE(x.empty()) << what << f;
    EXPECT_TRUE(x == ReadFile(b + f)) << what << ": " << f << " differs";
  }
  EXPECT_EQ(fs::exists(a + "/decisions.csv"), fs::exists(b + "/decisions.csv")) << what;
  EXPECT_TRUE(ReadFile(a + "/decisions.csv") == ReadFile(b + "/decisions.csv"))
      << what << ": decisions.csv differs";
}

}  // namespace swarm::integration
