// Models and experience cross the wire bit for bit, and every malformed kind of issue 21's table
// is refused with its reason before anything is built from it.
#include "idl/learning_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tests/idl/trained_policy.hpp"

namespace swarm::wire {
namespace {

using runfiles::DropReason;

using testing::ModelShape;
using testing::TrainedModel;

TEST(LearningConvertTest, PolicyRoundTripIsExact) {
  const core::learning::QPolicySnapshot s = TrainedModel();
  PolicyMessage message;
  message.Fill(s, 0, 42);
  EXPECT_EQ(message.msg().run_id, 42u);
  const Checked<core::learning::QPolicySnapshot> checked = FromWire(message.msg(), ModelShape());
  ASSERT_TRUE(checked.ok()) << checked.rejection().detail;
  const core::learning::QPolicySnapshot& back = checked.value();
  EXPECT_EQ(back.version, s.version);
  EXPECT_EQ(back.network.layer_sizes, s.network.layer_sizes);
  EXPECT_EQ(back.network.values, s.network.values);
  ASSERT_EQ(back.posteriors.size(), 2u);
  for (std::size_t a = 0; a < 2; ++a) {
    EXPECT_EQ(back.posteriors[a].precision_cholesky.triangularView<Eigen::Lower>().toDenseMatrix(),
              s.posteriors[a].precision_cholesky.triangularView<Eigen::Lower>().toDenseMatrix());
    EXPECT_EQ(back.posteriors[a].phi_y, s.posteriors[a].phi_y);
    EXPECT_EQ(back.posteriors[a].count, s.posteriors[a].count);
  }
}

// One malformed variant of a good wire Policy: what is broken and the reason expected.
struct PolicyCase {
  std::string what;
  DropReason reason;
  std::function<void(swarm_wire_Policy*, std::vector<double>* factor)> Break;
};

TEST(LearningConvertTest, EveryMalformedPolicyIsRefusedWithItsReason) {
  const core::learning::QPolicySnapshot s = TrainedModel();
  const RunShape shape = ModelShape();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::vector<PolicyCase> cases = {
      {"one parameter short", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->weights._length -= 1; }},
      {"another action count", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->num_actions = 3; }},
      // Wire values near 2^31: compared, never multiplied in int (no signed overflow).
      {"actions and atoms near 2^31", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) {
         m->num_actions = std::numeric_limits<std::int32_t>::max();
         m->atoms = std::numeric_limits<std::int32_t>::max();
       }},
      {"phi_y of the wrong size", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) {
         m->posteriors._buffer[0].phi_y._length = 2;
       }},
      {"no posteriors for a Bayesian run", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->posteriors._length = 0; }},
      {"another hidden layer size", DropReason::kShape,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->layer_sizes._buffer[1] = 7; }},
      {"model id outside the run's", DropReason::kRange,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->model_id = 1; }},
      {"negative observation count", DropReason::kRange,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->posteriors._buffer[1].count = -1; }},
      {"discount above 1", DropReason::kRange,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->discount = 1.5; }},
      {"NaN weight", DropReason::kNonFinite,
       [](swarm_wire_Policy* m, std::vector<double>*) {
         m->weights._buffer[3] = std::numeric_limits<float>::quiet_NaN();
       }},
      {"NaN phi_y", DropReason::kNonFinite,
       [](swarm_wire_Policy* m, std::vector<double>*) {
         m->posteriors._buffer[0].phi_y._buffer[2] = kNaN;
       }},
      {"infinite factor entry", DropReason::kNonFinite,
       [](swarm_wire_Policy*, std::vector<double>* f) {
         (*f)[1] = std::numeric_limits<double>::infinity();
       }},
      {"zero Cholesky diagonal", DropReason::kNotPositiveDefinite,
       [](swarm_wire_Policy*, std::vector<double>* f) { (*f)[0] = 0.0; }},
      {"negative Cholesky diagonal", DropReason::kNotPositiveDefinite,
       [](swarm_wire_Policy*, std::vector<double>* f) { (*f)[4 * 7 / 2] = -1.0; }},  // row 4
      {"prior lambda -1", DropReason::kPrior,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->prior_lambda = -1.0; }},
      {"prior a0 0", DropReason::kPrior,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->prior_a0 = 0.0; }},
      {"prior b0 NaN", DropReason::kPrior,
       [](swarm_wire_Policy* m, std::vector<double>*) { m->prior_b0 = kNaN; }},
  };
  for (const PolicyCase& c : cases) {
    PolicyMessage message;
    message.Fill(s, 0, 1);
    swarm_wire_Policy bad = message.msg();
    // A private copy of posterior 0's packed factor, so the case can break it.
    const dds_sequence_double& f = bad.posteriors._buffer[0].precision_cholesky;
    std::vector<double> factor(f._buffer, f._buffer + f._length);
    std::vector<swarm_wire_ActionPosterior> posteriors(
        bad.posteriors._buffer, bad.posteriors._buffer + bad.posteriors._length);
    posteriors[0].precision_cholesky._buffer = factor.data();
    bad.posteriors._buffer = posteriors.data();
    c.Break(&bad, &factor);
    const Checked<core::learning::QPolicySnapshot> checked = FromWire(bad, shape);
    ASSERT_FALSE(checked.ok()) << c.what;
    EXPECT_EQ(checked.rejection().reason, c.reason) << c.what << ": " << checked.rejection().detail;
    EXPECT_FALSE(checked.rejection().detail.empty()) << c.what;
  }
}

TEST(LearningConvertTest, AnyVersionIsWellFormed) {
  // Who may publish is provenance's question (idl/provenance.hpp), not the shape's.
  PolicyMessage message;
  message.Fill(TrainedModel(), 0, 1);
  swarm_wire_Policy m = message.msg();
  m.version = 4294967295u;
  const Checked<core::learning::QPolicySnapshot> checked = FromWire(m, ModelShape());
  ASSERT_TRUE(checked.ok());
  EXPECT_EQ(checked.value().version, 4294967295u);
}

core::formation::ExperienceBatch GoodBatch() {
  core::formation::ExperienceBatch b;
  b.robot_id = 2;
  b.episode = 5;
  b.sequence = 1;
  b.source = 77;
  b.last_of_episode = true;
  b.policy_version = 3;
  core::learning::Transition t;
  t.obs = Eigen::VectorXf::LinSpaced(3, 0.0f, 1.0f);
  t.next_obs = Eigen::VectorXf::LinSpaced(3, 1.0f, 2.0f);
  t.action = 1;
  t.reward = -0.0123;
  t.terminal = true;
  b.transitions = {t, t};
  t.obs[0] = 0.5f;
  t.action = 0;
  t.reward = -2.0;
  b.counterfactuals = {t};
  return b;
}

TEST(LearningConvertTest, ExperienceRoundTripIsExact) {
  const core::formation::ExperienceBatch b = GoodBatch();
  ExperienceMessage message;
  message.Fill(b, 9);
  const Checked<core::formation::ExperienceBatch> checked = FromWire(message.msg(), ModelShape());
  ASSERT_TRUE(checked.ok()) << checked.rejection().detail;
  const core::formation::ExperienceBatch& back = checked.value();
  EXPECT_EQ(back.robot_id, 2);
  EXPECT_EQ(back.episode, 5);
  EXPECT_EQ(back.sequence, 1);
  EXPECT_EQ(back.source, 77u);
  EXPECT_TRUE(back.last_of_episode);
  ASSERT_EQ(back.transitions.size(), 2u);
  EXPECT_EQ(back.transitions[1].obs, b.transitions[1].obs);
  EXPECT_EQ(back.transitions[1].next_obs, b.transitions[1].next_obs);
  EXPECT_EQ(back.transitions[1].reward, b.transitions[1].reward);
  EXPECT_TRUE(back.transitions[1].terminal);
  ASSERT_EQ(back.counterfactuals.size(), 1u);
  EXPECT_EQ(back.counterfactuals[0].obs, b.counterfactuals[0].obs);
  EXPECT_EQ(back.counterfactuals[0].action, 0);
  EXPECT_EQ(back.counterfactuals[0].reward, -2.0);
  EXPECT_TRUE(back.counterfactuals[0].terminal);
}

TEST(LearningConvertTest, EveryMalformedExperienceIsRefusedWithItsReason) {
  const RunShape shape = ModelShape();
  struct Case {
    std::string what;
    DropReason reason;
    std::function<void(core::formation::ExperienceBatch*)> Break;
  };
  const std::vector<Case> cases = {
      {"wrong observation length", DropReason::kShape,
       [](core::formation::ExperienceBatch* b) {
         for (auto& t : b->transitions) {
           t.obs = Eigen::VectorXf::Zero(81);
           t.next_obs = Eigen::VectorXf::Zero(81);
         }
       }},
      {"mixed lengths", DropReason::kShape,
       [](core::formation::ExperienceBatch* b) {
         b->transitions[1].next_obs = Eigen::VectorXf::Zero(2);
       }},
      {"action 999", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->transitions[0].action = 999; }},
      {"counterfactual's action 999", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->counterfactuals[0].action = 999; }},
      {"NaN counterfactual observation", DropReason::kNonFinite,
       [](core::formation::ExperienceBatch* b) {
         b->counterfactuals[0].obs[1] = std::numeric_limits<float>::quiet_NaN();
       }},
      {"negative action", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->transitions[0].action = -1; }},
      {"episode 2^31-1", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->episode = std::numeric_limits<int>::max(); }},
      {"episode past the run's", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->episode = 10; }},
      {"unknown robot", DropReason::kRange,
       [](core::formation::ExperienceBatch* b) { b->robot_id = 4; }},
      {"NaN observation", DropReason::kNonFinite,
       [](core::formation::ExperienceBatch* b) {
         b->transitions[1].obs[0] = std::numeric_limits<float>::quiet_NaN();
       }},
      {"infinite reward", DropReason::kNonFinite,
       [](core::formation::ExperienceBatch* b) {
         b->transitions[0].reward = std::numeric_limits<double>::infinity();
       }},
  };
  for (const Case& c : cases) {
    core::formation::ExperienceBatch b = GoodBatch();
    c.Break(&b);
    ExperienceMessage message;
    message.Fill(b, 9);
    const Checked<core::formation::ExperienceBatch> checked = FromWire(message.msg(), shape);
    ASSERT_FALSE(checked.ok()) << c.what;
    EXPECT_EQ(checked.rejection().reason, c.reason) << c.what << ": " << checked.rejection().detail;
  }
}

}  // namespace
}  // namespace swarm::wire
