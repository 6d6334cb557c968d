#include "idl/files/config_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarm::runfiles {
namespace {

const char* kValid = R"(scenario:
  name: t
  dt_s: 0.2
  formations:
    - goal_m: [2.0, 0.0]
      topology: leader_follower
      robots:
        - {offset_m: [0.0, 0.3], radius_m: 0.1}
        - {offset_m: [0.0, -0.3], radius_m: 0.1}
  obstacles: {pattern: side, count: 2, speed_mps: 0.3}
run: {episodes: 2, seed: 5, policy: scripted}
runtime: {mode: realtime, tick_hz: 20, domain_id: 7}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parsing `yaml` must fail naming `field` (and the file) in the message.
void ExpectRejected(const std::string& yaml, const std::string& field) {
  try {
    ParseRunConfig(yaml, "cfg.yaml");
    ADD_FAILURE() << "accepted; expected an error on " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.Field(), field) << e.what();
    EXPECT_EQ(e.File(), "cfg.yaml");
    EXPECT_EQ(std::string(e.what()).rfind("cfg.yaml: " + field + ": ", 0), 0u) << e.what();
  }
}

TEST(ConfigLoaderTest, ParsesAValidConfig) {
  const core::config::RunConfig c = ParseRunConfig(kValid, "cfg.yaml");
  EXPECT_EQ(c.scenario.name, "t");
  ASSERT_EQ(c.scenario.formations.size(), 1u);
  EXPECT_EQ(c.scenario.formations[0].topology, core::control::Topology::kLeaderFollower);
  EXPECT_EQ(c.scenario.formations[0].robots[1].offset_m, Eigen::Vector2d(0.0, -0.3));
  EXPECT_EQ(c.scenario.obstacles.pattern, core::config::ObstaclePattern::kSide);
  EXPECT_EQ(c.scenario.obstacles.speed_mps, 0.3);
  EXPECT_EQ(c.scenario.max_steps, 500);  // default
  EXPECT_EQ(c.run.episodes, 2);
  EXPECT_EQ(c.run.seed, 5u);
  EXPECT_EQ(c.run.policy, core::config::PolicyKind::kScripted);
  EXPECT_EQ(c.runtime.mode, core::config::RuntimeMode::kRealtime);
  EXPECT_EQ(c.runtime.domain_id, 7);
  EXPECT_FALSE(ParseRunConfig(Replace(kValid, "domain_id: 7", "domain_id: auto"), "x")
                   .runtime.domain_id.has_value());
  EXPECT_EQ(c.runtime.network_isolation, core::config::NetworkIsolation::kAuto);  // default
  EXPECT_EQ(ParseRunConfig(Replace(kValid, "domain_id: 7", "domain_id: 7, network_isolation: off"),
                           "x")
                .runtime.network_isolation,
            core::config::NetworkIsolation::kOff);
}

TEST(ConfigLoaderTest, RejectsMissingFields) {
  ExpectRejected("run: {episodes: 1}\n", "scenario");
  ExpectRejected(Replace(kValid,
                         "      robots:\n        - {offset_m: [0.0, 0.3], radius_m: 0.1}\n"
                         "        - {offset_m: [0.0, -0.3], radius_m: 0.1}\n",
                         ""),
                 "scenario.formations[0].robots");
}

TEST(ConfigLoaderTest, RejectsUnknownFields) {
  ExpectRejected(Replace(kValid, "  dt_s: 0.2", "  dt_s: 0.2\n  dt: 0.1"), "scenario.dt");
  ExpectRejected(Replace(kValid, "radius_m: 0.1}\n        - {offset_m: [0.0, -0.3]",
                         "radius_m: 0.1, mass: 2}\n        - {offset_m: [0.0, -0.3]"),
                 "scenario.formations[0].robots[0].mass");
  ExpectRejected(std::string(kValid) + "extra: 1\n", "extra");
}

TEST(ConfigLoaderTest, RejectsWrongTypes) {
  ExpectRejected(Replace(kValid, "dt_s: 0.2", "dt_s: fast"), "scenario.dt_s");
  ExpectRejected(Replace(kValid, "episodes: 2", "episodes: 2.5"), "run.episodes");
  ExpectRejected(Replace(kValid, "goal_m: [2.0, 0.0]", "goal_m: 2.0"),
                 "scenario.formations[0].goal_m");
  ExpectRejected(Replace(kValid, "dt_s: 0.2", "dt_s: [0.2]"), "scenario.dt_s");
  ExpectRejected(Replace(kValid, "domain_id: 7", "domain_id: seven"), "runtime.domain_id");
}

TEST(ConfigLoaderTest, RejectsNonPositiveRadiusSpeedAndTimeStep) {
  ExpectRejected(Replace(kValid, "[0.0, -0.3], radius_m: 0.1", "[0.0, -0.3], radius_m: -0.1"),
                 "scenario.formations[0].robots[1].radius_m");
  ExpectRejected(Replace(kValid, "speed_mps: 0.3", "speed_mps: 0"), "scenario.obstacles.speed_mps");
  ExpectRejected(Replace(kValid, "dt_s: 0.2", "dt_s: 0"), "scenario.dt_s");
}

TEST(ConfigLoaderTest, RejectsUnknownNames) {
  ExpectRejected(Replace(kValid, "topology: leader_follower", "topology: star"),
                 "scenario.formations[0].topology");
  ExpectRejected(Replace(kValid, "policy: scripted", "policy: bnl-ucb"), "run.policy");
  ExpectRejected(Replace(kValid, "pattern: side", "pattern: circle"), "scenario.obstacles.pattern");
  ExpectRejected(Replace(kValid, "domain_id: 7", "domain_id: 7, network_isolation: vpn"),
                 "runtime.network_isolation");
  ExpectRejected(Replace(kValid, "mode: realtime", "mode: turbo"), "runtime.mode");
}

TEST(ConfigLoaderTest, RejectsAGraphWithoutSpanningTree) {
  ExpectRejected(Replace(kValid, "topology: leader_follower",
                         "topology: custom\n      adjacency: [[0, 0], [0, 0]]"),
                 "scenario.formations[0].adjacency");
}

TEST(ConfigLoaderTest, RejectsTooManyParticipants) {
  std::string robots;
  for (int i = 0; i < 115; ++i) {
    robots += "        - {offset_m: [" + std::to_string(i) + ".0, 5.0]}\n";
  }
  ExpectRejected(Replace(kValid, "        - {offset_m: [0.0, 0.3], radius_m: 0.1}\n", robots),
                 "scenario.formations");
}

TEST(ConfigLoaderTest, RejectsBadFiles) {
  const std::filesystem::path dir = std::filesystem::path(BNL_BINARY_DIR) / "test_config_loader";
  std::filesystem::create_directories(dir);
  auto expect_file_error = [](const std::filesystem::path& p, const std::string& what) {
    try {
      LoadRunConfig(p);
      ADD_FAILURE() << "accepted " << p;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.File(), p.string());
      EXPECT_TRUE(e.Field().empty());
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_file_error(dir / "does_not_exist.yaml", "cannot read");
  expect_file_error(dir, "cannot read");  // a directory
  std::ofstream(dir / "empty.yaml").close();
  expect_file_error(dir / "empty.yaml", "empty");
  std::ofstream(dir / "comments.yaml") << "# nothing here\n";
  expect_file_error(dir / "comments.yaml", "empty");
  std::ofstream(dir / "broken.yaml") << "scenario: {name: [unclosed\n";
  expect_file_error(dir / "broken.yaml", "invalid YAML");
  ExpectRejected("- just\n- a list\n", "(top level)");
}

TEST(ConfigLoaderTest, DumpRoundTrips) {
  const core::config::RunConfig c = ParseRunConfig(kValid, "cfg.yaml");
  const std::string dumped = DumpRunConfig(c);
  const core::config::RunConfig back = ParseRunConfig(dumped, "dumped.yaml");
  EXPECT_EQ(DumpRunConfig(back), dumped);
  EXPECT_EQ(back.scenario.unicycle.max_turn_rad, c.scenario.unicycle.max_turn_rad);
  EXPECT_EQ(back.scenario.actions.heading_deltas_rad, c.scenario.actions.heading_deltas_rad);
  EXPECT_EQ(back.runtime.domain_id, 7);
}

TEST(ConfigLoaderTest, ShippedScenariosLoadAndRoundTrip) {
  const std::filesystem::path dir = std::filesystem::path(BNL_SOURCE_DIR) / "configs/scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const core::config::RunConfig c = LoadRunConfig(entry.path());
    EXPECT_EQ(DumpRunConfig(ParseRunConfig(DumpRunConfig(c), "x")), DumpRunConfig(c))
        << entry.path();
  }
  EXPECT_GE(count, 7);
}

}  // namespace
}  // namespace swarm::runfiles
