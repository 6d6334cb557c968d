// The fixed Fig. 7 scenario files generate exactly the episodes they generated before the
// scenario generator of issue 20 (core/formation/scenario.hpp): a digest of every generated
// number (robot starts, obstacle plans) over seeds 1, 1001 and 2001, episodes 0-49, per file.
// The expected digests were computed with the generator at commit 0c07d09, before the change.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include "core/formation/scenario.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::core::formation {
namespace {

namespace fs = std::filesystem;

// FNV-1a over the bit patterns of the doubles, in generation order.
struct Digest {
  std::uint64_t h{0xcbf29ce484222325ull};
  void Add(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
  void Add(const Eigen::Vector2d& p) {
    Add(p.x());
    Add(p.y());
  }
};

std::uint64_t DigestOf(const std::string& file) {
  const config::RunConfig c =
      runfiles::LoadRunConfig(fs::path(BNL_SOURCE_DIR) / "configs" / file);
  Digest d;
  for (std::uint64_t seed : {1ull, 1001ull, 2001ull}) {
    for (int episode = 0; episode < 50; ++episode) {
      const EpisodeScenario e = GenerateEpisode(c.scenario, seed, episode);
      for (const RobotStart& r : e.robots) {
        d.Add(r.p_m);
        d.Add(r.heading_rad);
      }
      for (const ObstaclePlan& o : e.obstacles) {
        d.Add(o.start_m);
        d.Add(o.goal_m);
        d.Add(o.speed_mps);
        d.Add(o.delay_s);
        d.Add(o.radius_m);
      }
    }
  }
  return d.h;
}

TEST(Fig7ScenarioDigestTest, FixedConfigsGenerateTheSameEpisodes) {
  const std::pair<const char*, std::uint64_t> expected[] = {
      {"scenarios/formation_opposite.yaml", 0xaf8f2d1a8b75c5a0ull},
      {"scenarios/formation_side.yaml", 0x9fa28a66701c01efull},
      {"scenarios/formation_spread.yaml", 0x6b452d7782566e42ull},
      {"scenarios/formation_no_obstacles.yaml", 0x4ff2ab66b2b1699cull},
      {"experiments/formation_learn.yaml", 0x37368b7c114cc638ull},
      {"experiments/formation_learn_stage2.yaml", 0x3b3dc9ff6c45ad9cull},
      {"experiments/formation_learn_stage3.yaml", 0x3b3dc9ff6c45ad9cull},
  };
  for (const auto& [file, digest] : expected) {
    const std::uint64_t got = DigestOf(file);
    EXPECT_EQ(got, digest) << file << ": digest 0x" << std::hex << got;
  }
}

}  // namespace
}  // namespace swarm::core::formation
