#pragma once
// A small trained QPolicySnapshot and the RunShape of its run, shared by the tests of the
// `swarm/policy` wire message (learning_convert_test, policy_wire_fields_test).
#include "core/learning/q_learner.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "idl/run_shape.hpp"

namespace swarm::wire::testing {

// 3 observation values, 2 actions, hidden layers 6 and 5, 11 atoms on [-1, 1]; trained 5 steps
// on 20 transitions and published once.
inline core::learning::QPolicySnapshot TrainedModel() {
  core::learning::QLearnerConfig c;
  c.network.hidden_sizes = {6, 5};
  c.network.support = {11, -1.0, 1.0};
  c.batch_size = 4;
  core::math::Rng init(1);
  core::learning::QLearner learner(3, 2, c, init);
  for (int i = 0; i < 20; ++i) {
    core::learning::Transition t;
    t.obs = Eigen::VectorXf::Constant(3, 0.1f * i);
    t.next_obs = Eigen::VectorXf::Constant(3, 0.1f * (i + 1));
    t.action = i % 2;
    t.reward = 0.05 * i;
    learner.Add(t);
  }
  core::math::Rng rng(2);
  learner.Train(5, rng);
  return learner.Publish();
}

// The shape of TrainedModel's run: features of 5; 4 robots, 10 episodes.
inline RunShape ModelShape() {
  RunShape s;
  s.robots = 4;
  s.bodies = 4;
  s.episodes = 10;
  s.observation_size = 3;
  s.num_actions = 2;
  s.atoms = 11;
  s.feature_size = 5;
  s.models = 1;
  s.bayesian = true;
  s.layer_sizes = {3, 6, 5, 22};
  return s;
}

}  // namespace swarm::wire::testing
