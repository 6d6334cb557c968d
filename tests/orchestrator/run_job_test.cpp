// What `swarm eval` and `swarm run --resume` choose when the user does not say
// (orchestrator/run_job.hpp, orchestrator/experiment_record.hpp).
#include "orchestrator/run_job.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "idl/files/config_loader.hpp"
#include "orchestrator/experiment_record.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

TEST(UnseenEvaluationSeed, KeepsTheConfigSeedUnlessTrainingUsedIt) {
  EXPECT_EQ(UnseenEvaluationSeed(1001, 1), 1001u);
  EXPECT_EQ(UnseenEvaluationSeed(1, 1), 2u);
  EXPECT_EQ(UnseenEvaluationSeed(0, 0), 1u);
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(UnseenEvaluationSeed(kMax, kMax), kMax - 1);
  EXPECT_EQ(UnseenEvaluationSeed(kMax, 3), kMax);
}

class ExperimentRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bnl_experiment_record_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ExperimentRecordTest, RoundTripsAndIsAbsentFromOlderFolders) {
  EXPECT_EQ(ReadExperimentRecord(dir_), std::nullopt);
  WriteExperimentRecord(dir_, {"configs/experiments/formation_learn.yaml", 3000});
  const std::optional<ExperimentRecord> r = ReadExperimentRecord(dir_);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->config, "configs/experiments/formation_learn.yaml");
  EXPECT_EQ(r->episodes, 3000);
}

TEST_F(ExperimentRecordTest, AMalformedRecordIsAConfigErrorNamingTheFile) {
  const fs::path file = dir_ / kExperimentRecordName;
  for (const char* text :
       {"{", "{\"config\": \"x.yaml\"}", "{\"config\": \"x\", \"episodes\": 0}"}) {
    std::ofstream(file) << text;
    try {
      ReadExperimentRecord(dir_);
      ADD_FAILURE() << "accepted " << text;
    } catch (const runfiles::ConfigError& e) {
      EXPECT_EQ(e.File(), file.string()) << text;
    }
  }
}

}  // namespace
}  // namespace swarm::orchestrator
