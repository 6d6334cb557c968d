#pragma once
// Test helpers for "the actors regress on the learner's n-step targets" (q_actor_test,
// mdp_agent_test, tests/robot_agent/learned_policy_test): a hand-worked stream of one-step
// transitions and the comparison of an actor's rank-one posteriors with a learner's refit.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/learning/q_policy_snapshot.hpp"
#include "core/learning/transition.hpp"
#include "core/math/bayes_linreg.hpp"

namespace swarm::core::learning {

/// States s_0..s_7 of the stream (obs_dim 2).
inline Eigen::VectorXf StreamState(int i) {
  return Eigen::Vector2f(0.2f * static_cast<float>(i) - 0.7f, std::cos(static_cast<float>(i)));
}

/// Two episodes of a two-action stream, reward r_t = t + 1:
///   s0 -a0-> s1 -a1-> s2 -a0-> s3 -a1-> s4 (terminal), then s5 -a0-> s6 -a1-> s7 (truncated).
inline std::vector<Transition> HandWorkedStream() {
  std::vector<Transition> stream;
  for (int t = 0; t < 6; ++t) {
    const int from = t < 4 ? t : t + 1;
    Transition step;
    step.obs = StreamState(from);
    step.next_obs = StreamState(from + 1);
    step.action = t % 2;
    step.reward = t + 1.0;
    step.terminal = t == 3;
    stream.push_back(step);
  }
  return stream;
}

/// Every posterior of `rank_one` equals the refit one of `refit` (count exactly; y'y, Phi y and
/// the lower Cholesky factor entry-wise to tol (1 + |refit value|)).
inline void ExpectRankOneIsTheRefit(const std::vector<math::BayesLinReg>& rank_one,
                                    const QPolicySnapshot& refit, double tol) {
  ASSERT_EQ(rank_one.size(), refit.posteriors.size());
  for (std::size_t a = 0; a < rank_one.size(); ++a) {
    const math::BayesLinRegState r = rank_one[a].State();
    const math::BayesLinRegState& b = refit.posteriors[a];
    EXPECT_EQ(r.count, b.count) << "action " << a;
    EXPECT_NEAR(r.yy, b.yy, tol * (1.0 + std::abs(b.yy))) << "action " << a;
    ASSERT_EQ(r.phi_y.size(), b.phi_y.size());
    for (Eigen::Index i = 0; i < b.phi_y.size(); ++i) {
      EXPECT_NEAR(r.phi_y[i], b.phi_y[i], tol * (1.0 + std::abs(b.phi_y[i])))
          << "action " << a << ", phi_y " << i;
    }
    ASSERT_EQ(r.precision_cholesky.rows(), b.precision_cholesky.rows());
    for (Eigen::Index j = 0; j < b.precision_cholesky.cols(); ++j) {
      for (Eigen::Index i = j; i < b.precision_cholesky.rows(); ++i) {
        EXPECT_NEAR(r.precision_cholesky(i, j), b.precision_cholesky(i, j),
                    tol * (1.0 + std::abs(b.precision_cholesky(i, j))))
            << "action " << a << ", L(" << i << ", " << j << ")";
      }
    }
  }
}

}  // namespace swarm::core::learning
