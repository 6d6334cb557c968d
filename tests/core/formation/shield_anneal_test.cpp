// The shield anneal (core/formation/shield_anneal.hpp): p(e) against its closed form, the share
// of episodes that apply the shield against p(e), determinism, and the disabled default.
#include "core/formation/shield_anneal.hpp"

#include <gtest/gtest.h>

namespace swarm::core::formation {
namespace {

config::ShieldAnnealConfig Anneal(int from, int to) { return {true, from, to}; }

TEST(ShieldAnnealTest, ProbabilityFallsLinearlyFromOneToZero) {
  const config::ShieldAnnealConfig a = Anneal(4000, 5000);
  EXPECT_EQ(ShieldProbability(a, 0), 1.0);
  EXPECT_EQ(ShieldProbability(a, 4000), 1.0);
  EXPECT_DOUBLE_EQ(ShieldProbability(a, 4250), 0.75);
  EXPECT_DOUBLE_EQ(ShieldProbability(a, 4999), 0.001);
  EXPECT_EQ(ShieldProbability(a, 5000), 0.0);
  EXPECT_EQ(ShieldProbability(a, 9000), 0.0);
  EXPECT_EQ(ShieldProbability(config::ShieldAnnealConfig{}, 9000), 1.0);  // disabled
}

TEST(ShieldAnnealTest, AppliesTheShieldToTheShareOfEpisodesTheProbabilitySays) {
  const config::ShieldAnnealConfig a = Anneal(0, 40000);
  // Episodes 10 000-29 999: p falls from 0.75 to 0.25, mean 0.5. Binomial with n = 20 000 and
  // p near 0.5: standard deviation of the share 0.0035, so +-0.02 is more than 5 of them.
  int applied = 0;
  for (int e = 10000; e < 30000; ++e) applied += ShieldAppliesInEpisode(a, 1, e) ? 1 : 0;
  EXPECT_NEAR(applied / 20000.0, 0.5, 0.02);
  // Before from_episode always, from to_episode on never, whatever the seed.
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    for (int e = 0; e <= 200; ++e) {
      EXPECT_TRUE(ShieldAppliesInEpisode(Anneal(200, 300), seed, e));
      EXPECT_FALSE(ShieldAppliesInEpisode(Anneal(200, 300), seed, e + 300));
    }
  }
  // Disabled: every episode.
  for (int e = 0; e < 1000; ++e) EXPECT_TRUE(ShieldAppliesInEpisode({}, 1, e));
}

TEST(ShieldAnnealTest, TheDrawDependsOnlyOnSeedAndEpisode) {
  const config::ShieldAnnealConfig a = Anneal(0, 1000);
  int differs = 0;
  for (int e = 0; e < 1000; ++e) {
    EXPECT_EQ(ShieldAppliesInEpisode(a, 5, e), ShieldAppliesInEpisode(a, 5, e));
    differs += ShieldAppliesInEpisode(a, 5, e) != ShieldAppliesInEpisode(a, 6, e) ? 1 : 0;
  }
  // Two seeds draw independently: where p is near 0.5 they disagree about half the time; over
  // the whole window on sum 2 p (1 - p) = 1/3 of the episodes (about 333 +- 15).
  EXPECT_GT(differs, 250);
  EXPECT_LT(differs, 420);
}

}  // namespace
}  // namespace swarm::core::formation
