// Replay ring and n-step returns.
#include <gtest/gtest.h>

#include <cmath>

#include "core/learning/n_step.hpp"
#include "core/learning/replay_buffer.hpp"

namespace swarm::core::learning {
namespace {

Transition Step(float x, double r, bool terminal = false) {
  Transition t;
  t.obs = Eigen::VectorXf::Constant(2, x);
  t.next_obs = Eigen::VectorXf::Constant(2, x + 1.0f);
  t.action = static_cast<int>(x) % 3;
  t.reward = r;
  t.terminal = terminal;
  return t;
}

TEST(ReplayBufferTest, RingOverwritesTheOldestAndRestores) {
  ReplayBuffer buffer(2, 3);
  for (int i = 0; i < 5; ++i) buffer.Add(Step(static_cast<float>(i), i));
  EXPECT_EQ(buffer.Size(), 3);
  EXPECT_EQ(buffer.TotalAdded(), 5);
  EXPECT_EQ(buffer.Reward(buffer.SlotOfAge(0)), 4.0);  // newest
  EXPECT_EQ(buffer.Reward(buffer.SlotOfAge(2)), 2.0);  // oldest kept
  ReplayBuffer copy(2, 3);
  copy.Restore(buffer.State());
  for (int age = 0; age < 3; ++age) {
    EXPECT_EQ(copy.Reward(copy.SlotOfAge(age)), buffer.Reward(buffer.SlotOfAge(age)));
    EXPECT_EQ(copy.Obs(copy.SlotOfAge(age)), buffer.Obs(buffer.SlotOfAge(age)));
  }
  math::Rng rng(1);
  for (int k = 0; k < 100; ++k) {
    const int s = buffer.SampleSlot(rng);
    EXPECT_GE(s, 0);
    EXPECT_LT(s, 3);
  }
  ReplayBuffer other(3, 3);
  EXPECT_THROW(other.Restore(buffer.State()), std::invalid_argument);
  Transition bad = Step(0.0f, 0.0);
  bad.obs = Eigen::VectorXf::Zero(3);
  EXPECT_THROW(buffer.Add(bad), std::invalid_argument);
}

TEST(NStepTest, SumsDiscountedRewardsAndStopsAtTerminals) {
  NStepAccumulator acc(3, 0.5);
  std::vector<Transition> out;
  acc.Push(Step(0, 1.0), &out);
  acc.Push(Step(1, 2.0), &out);
  EXPECT_TRUE(out.empty());
  acc.Push(Step(2, 4.0), &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].reward, 1.0 + 0.5 * 2.0 + 0.25 * 4.0);
  EXPECT_EQ(out[0].steps, 3);
  EXPECT_EQ(out[0].obs[0], 0.0f);
  EXPECT_EQ(out[0].next_obs[0], 3.0f);  // x_{t+3}
  EXPECT_FALSE(out[0].terminal);
  // A terminal step closes every open window at once.
  acc.Push(Step(3, 8.0, /*terminal=*/true), &out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_DOUBLE_EQ(out[1].reward, 2.0 + 0.5 * 4.0 + 0.25 * 8.0);
  EXPECT_TRUE(out[1].terminal);
  EXPECT_EQ(out[2].steps, 2);
  EXPECT_DOUBLE_EQ(out[2].reward, 4.0 + 0.5 * 8.0);
  EXPECT_EQ(out[3].steps, 1);
  EXPECT_DOUBLE_EQ(out[3].reward, 8.0);
}

TEST(NStepTest, FlushEndsATruncatedStreamAndGapsStartNewOnes) {
  NStepAccumulator acc(3, 0.9);
  std::vector<Transition> out;
  acc.Push(Step(0, 1.0), &out);
  acc.Push(Step(1, 1.0), &out);
  acc.Flush(&out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].steps, 2);
  EXPECT_NEAR(out[0].reward, 1.9, 1e-12);
  EXPECT_FALSE(out[0].terminal);  // truncated, still bootstraps (with gamma^2)
  out.clear();
  acc.Push(Step(0, 1.0), &out);
  acc.Push(Step(5, 1.0), &out);  // obs 5 != next_obs 1: a gap
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].steps, 1);
  NStepAccumulator one(1, 0.9);
  out.clear();
  one.Push(Step(0, 3.0), &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].reward, 3.0);
  EXPECT_THROW(NStepAccumulator(0, 0.9), std::invalid_argument);
}

// Observations of another size are a gap too, told by their sizes before any value is compared
// (Eigen's != on different sizes is undefined behaviour with NDEBUG; issue 21).
TEST(NStepTest, AnObservationOfAnotherSizeStartsANewStream) {
  NStepAccumulator acc(3, 0.9);
  std::vector<Transition> out;
  acc.Push(Step(0, 1.0), &out);
  Transition longer = Step(1, 1.0);
  longer.obs = Eigen::VectorXf::Constant(5, 1.0f);
  acc.Push(longer, &out);
  ASSERT_EQ(out.size(), 1u);  // the first stream was flushed: one window of one step
  EXPECT_EQ(out[0].steps, 1);
  EXPECT_EQ(out[0].obs.size(), 2);
}

}  // namespace
}  // namespace swarm::core::learning
