#include "core/learning/bandit_agent.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/envs/mushroom.hpp"

namespace swarm::core::learning {
namespace {

const envs::MushroomData& Data() {
  static const envs::MushroomData data = [] {
    std::ifstream in(BNL_SOURCE_DIR "/data/mushroom/agaricus-lepiota.data", std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return envs::ParseMushroom(buffer.str());
  }();
  return data;
}

struct Outcome {
  std::vector<double> regret;  // cumulative pseudo-regret
  int eats_last_third{0};
  AgentDiagnostics diagnostics;
};

Outcome RunMushroom(BanditAlgorithm algo, const BanditAgentConfig& config, int steps,
                    std::uint64_t seed) {
  const envs::MushroomBandit env(Data());
  math::Rng init = math::MakeRng(seed, {1}), agent_rng = math::MakeRng(seed, {2}),
            env_rng = math::MakeRng(seed, {3});
  BanditAgent agent(algo, env.Dims(), envs::kMushroomActions, config, init, steps);
  Outcome out;
  double total = 0.0;
  Eigen::VectorXf x;
  for (int t = 0; t < steps; ++t) {
    const int i = env.SampleContext(env_rng);
    x = env.Context(i).transpose();
    const int a = agent.Act(x, agent_rng);
    EXPECT_TRUE(a == envs::kEat || a == envs::kNoEat);
    agent.Observe(x, a, env.SampleReward(i, a, env_rng), agent_rng);
    total += env.PseudoRegret(i, a);
    out.regret.push_back(total);
    if (3 * t >= 2 * steps && a == envs::kEat) ++out.eats_last_third;
  }
  out.diagnostics = agent.Diagnostics();
  return out;
}

TEST(BanditAgent, NamesRoundTrip) {
  for (BanditAlgorithm a :
       {BanditAlgorithm::kBnlIds, BanditAlgorithm::kBnlTs, BanditAlgorithm::kBootTs,
        BanditAlgorithm::kBnnTs, BanditAlgorithm::kUniform, BanditAlgorithm::kGreedy}) {
    EXPECT_EQ(ParseBanditAlgorithm(Name(a)), a);
  }
  EXPECT_FALSE(ParseBanditAlgorithm("bnl-ucb").has_value());
}

TEST(BanditAgent, ShortBnlIdsRunBeatsUniformWithoutCollapse) {
  const int steps = 1500;
  const Outcome ids = RunMushroom(BanditAlgorithm::kBnlIds, {}, steps, 7);
  const Outcome uniform = RunMushroom(BanditAlgorithm::kUniform, {}, steps, 7);
  // Uniform's expected pseudo-regret is ~0.98 per step; BNL-IDS must be far below it.
  EXPECT_GT(uniform.regret.back(), 0.8 * steps);
  EXPECT_LT(ids.regret.back(), 0.35 * uniform.regret.back());
  // No collapse: it still eats (the oracle eats ~52%) and most feature units are alive.
  EXPECT_GT(ids.eats_last_third, steps / 3 / 4);
  EXPECT_EQ(ids.diagnostics.feature_units, 50);
  EXPECT_LT(ids.diagnostics.dead_units, 25);
  EXPECT_EQ(ids.diagnostics.nonfinite_steps, 0);
}

TEST(BanditAgent, SameSeedSameRegretCurve) {
  BanditAgentConfig config;
  config.model.network.steps_per_retrain = 20;
  config.bootstrap.num_models = 2;
  for (BanditAlgorithm a :
       {BanditAlgorithm::kBnlIds, BanditAlgorithm::kBnlTs, BanditAlgorithm::kBootTs,
        BanditAlgorithm::kBnnTs, BanditAlgorithm::kGreedy, BanditAlgorithm::kUniform}) {
    SCOPED_TRACE(std::string(Name(a)));
    const Outcome first = RunMushroom(a, config, 260, 11);
    const Outcome second = RunMushroom(a, config, 260, 11);
    EXPECT_EQ(first.regret, second.regret);
    const Outcome other = RunMushroom(a, config, 260, 12);
    EXPECT_NE(first.regret, other.regret);
  }
}

TEST(BanditAgent, InitialPullsAreRoundRobin) {
  BanditAgentConfig config;
  config.initial_pulls = 3;
  math::Rng init(1), rng(2);
  BanditAgent agent(BanditAlgorithm::kGreedy, 117, 2, config, init);
  const Eigen::VectorXf x = Data().contexts.row(0).transpose();
  for (int t = 0; t < 6; ++t) {
    const int a = agent.Act(x, rng);
    EXPECT_EQ(a, t % 2);
    agent.Observe(x, a, 0.0, rng);
  }
}

TEST(BanditAgent, RejectsBadConfig) {
  BanditAgentConfig config;
  config.ids.lambda = -1.0;
  math::Rng init(1);
  EXPECT_THROW(BanditAgent(BanditAlgorithm::kBnlIds, 117, 2, config, init), std::invalid_argument);
  config = {};
  config.bootstrap.probability = 0.0;
  EXPECT_THROW(BanditAgent(BanditAlgorithm::kBootTs, 117, 2, config, init), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
