// `swarm calibrate-gate`'s logic (orchestrator/gate_calibration.hpp): the type-7 quantile against
// its closed form, the zetas read from decisions.csv, the gate written into the checkpoint, and
// the shield recorded with --shield from the runs' configs.
#include "orchestrator/gate_calibration.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl/files/config_loader.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

const fs::path kSpread = fs::path(BNL_SOURCE_DIR) / "configs/scenarios/formation_spread.yaml";

class GateCalibrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "bnl-gate-calibration-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A run folder `name` whose decisions.csv holds one row per zeta ("" for a tick without a
  // learned decision) and whose config.yaml is formation_spread.yaml plus `learning_yaml`.
  fs::path Run(const std::string& name, const std::vector<std::string>& zetas,
               const std::string& learning_yaml = "") const {
    const fs::path run = dir_ / name;
    fs::create_directories(run);
    std::ofstream csv(run / "decisions.csv");
    csv << world_sim::kDecisionsHeader << "\n";
    for (std::size_t i = 0; i < zetas.size(); ++i) {
      csv << "0," << i << ",0," << (zetas[i].empty() ? "-1" : "12") << "," << zetas[i]
          << ",0,,,,\n";
    }
    std::ifstream base(kSpread);
    std::ofstream config(run / "config.yaml");
    config << base.rdbuf() << learning_yaml;
    return run;
  }

  fs::path dir_;
};

const std::string kShield1s =
    "learning:\n  safety_shield: {enabled: true, horizon_s: 1.0, margin_m: 0.0}\n";

TEST(QuantileTest, InterpolatesBetweenOrderStatisticsAsTypeSeven) {
  // h = (N - 1) q on the sorted values {1, 2, 4, 8, 16}: q = 0.9 gives h = 3.6, so
  // 8 + 0.6 * (16 - 8) = 12.8; q = 0.5 the median 4; the ends are the extremes.
  const std::vector<double> v = {8.0, 1.0, 16.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.9), 12.8);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 16.0);
  EXPECT_DOUBLE_EQ(Quantile({3.5}, 0.99), 3.5);
  EXPECT_THROW(Quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(Quantile(v, 1.5), std::invalid_argument);
}

TEST_F(GateCalibrationTest, ReadsTheZetasOfLearnedDecisionsAndRefusesMalformedOnes) {
  EXPECT_EQ(ReadDecisionZetas(Run("a", {"0.5", "", "2"})), (std::vector<double>{0.5, 2.0}));
  EXPECT_THROW(ReadDecisionZetas(Run("negative", {"-0.1"})), std::runtime_error);
  EXPECT_THROW(ReadDecisionZetas(Run("text", {"x"})), std::runtime_error);
}

TEST_F(GateCalibrationTest, WritesTheGateAtTheQuantileOfEveryRunsZetas) {
  learner::PolicyCheckpoint in;
  in.header.policy = "bnl-ids";
  std::size_t decisions = 0;
  const learner::PolicyCheckpoint out =
      CalibrateGate(in, {Run("a", {"1", "4", ""}), Run("b", {"2", "8", "16"})}, 0.9,
                    core::config::EpistemicFallback::kOrca, &decisions);
  EXPECT_EQ(decisions, 5u);
  ASSERT_TRUE(out.header.epistemic_gate.has_value());
  EXPECT_TRUE(out.header.epistemic_gate->enabled);
  EXPECT_DOUBLE_EQ(out.header.epistemic_gate->zeta_threshold, 12.8);
  EXPECT_EQ(out.header.epistemic_gate->fallback, core::config::EpistemicFallback::kOrca);
  EXPECT_FALSE(out.header.safety_shield.enabled);  // untouched without --shield
  EXPECT_THROW(CalibrateGate(in, {Run("none", {"", ""})}, 0.9,
                             core::config::EpistemicFallback::kOrca, &decisions),
               std::invalid_argument);
}

TEST_F(GateCalibrationTest, RecordsTheShieldTheRunsPlayedWith) {
  const core::config::SafetyShieldConfig shield =
      ShieldOfRuns({Run("a", {"1"}, kShield1s), Run("b", {"2"}, kShield1s)});
  EXPECT_TRUE(shield.enabled);
  EXPECT_DOUBLE_EQ(shield.horizon_s, 1.0);
  EXPECT_DOUBLE_EQ(shield.margin_m, 0.0);

  learner::PolicyCheckpoint unshielded;  // trained without the shield
  const learner::PolicyCheckpoint out = WithShield(unshielded, shield);
  EXPECT_EQ(out.header.safety_shield, shield);
  // What `swarm eval` then runs: a config without a shield adopts the checkpoint's.
  core::config::RunConfig config = runfiles::LoadRunConfig(kSpread);
  ASSERT_FALSE(config.learning.safety_shield.enabled);
  learner::AdoptTrainedFilters(out.header, &config, "gated.ckpt");
  EXPECT_EQ(config.learning.safety_shield, shield);
  // A checkpoint trained with the same shield keeps it.
  EXPECT_EQ(WithShield(out, shield).header.safety_shield, shield);
}

TEST_F(GateCalibrationTest, RefusesRunsWithoutTheShieldOrWithDifferentOnesAndAnotherTrainedShield) {
  EXPECT_THROW(ShieldOfRuns({Run("off", {"1"})}), std::invalid_argument);
  EXPECT_THROW(ShieldOfRuns({Run("a", {"1"}, kShield1s),
                             Run("b", {"1"},
                                 "learning:\n  safety_shield: {enabled: true, horizon_s: 2.0, "
                                 "margin_m: 0.0}\n")}),
               std::invalid_argument);
  EXPECT_THROW(ShieldOfRuns({}), std::invalid_argument);
  learner::PolicyCheckpoint trained;
  trained.header.safety_shield = {.enabled = true, .horizon_s = 2.0, .margin_m = 0.05};
  EXPECT_THROW(WithShield(trained, ShieldOfRuns({Run("c", {"1"}, kShield1s)})),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::orchestrator
