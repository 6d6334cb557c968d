#include "core/control/consensus.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/control/graph.hpp"

namespace swarm::core::control {
namespace {

// Closed loop of single integrators p_i += dt v_i with Eq. 13 (beta = 0: pure formation keeping),
// every robot using its neighbours' velocities from the previous step, as in the lockstep runtime.
std::vector<Eigen::Vector2d> Simulate(const Graph& g, const ConsensusGains& gains,
                                      const std::vector<Eigen::Vector2d>& offsets,
                                      std::vector<Eigen::Vector2d> p, int steps) {
  const int n = g.Size();
  std::vector<Eigen::Vector2d> v(n, Eigen::Vector2d::Zero());
  for (int k = 0; k < steps; ++k) {
    std::vector<Eigen::Vector2d> next(n);
    for (int i = 0; i < n; ++i) {
      std::vector<NeighbourTerm> terms;
      for (int j : g.InNeighbours(i))
        terms.push_back({p[j], v[j], offsets[i] - offsets[j], g.Weight(i, j)});
      next[i] = FormationVelocity(gains, p[i], p[i], terms);
    }
    for (int i = 0; i < n; ++i) p[i] += 0.2 * next[i];
    v = next;
  }
  return p;
}

double WorstOffsetError(const std::vector<Eigen::Vector2d>& p,
                        const std::vector<Eigen::Vector2d>& offsets) {
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      worst = std::max(worst, ((p[i] - p[j]) - (offsets[i] - offsets[j])).norm());
    }
  }
  return worst;
}

const std::vector<Eigen::Vector2d> kOffsets{{0.3, 0.3}, {0.3, -0.3}, {-0.3, 0.3}, {-0.3, -0.3}};
const std::vector<Eigen::Vector2d> kStart{{1.0, 2.0}, {-2.0, 0.5}, {0.5, -1.5}, {3.0, 1.0}};

TEST(ConsensusTest, SingleTermMatchesEq13) {
  const ConsensusGains gains{0.5, 0.25, 2.0, false};
  const NeighbourTerm n{{1.0, 0.0}, {0.1, 0.2}, {0.5, 0.0}, 2.0};
  const Eigen::Vector2d p_i(0.0, 1.0);
  const Eigen::Vector2d goal(4.0, 1.0);
  const NeighbourTerm terms[] = {n};
  const Eigen::Vector2d v = FormationVelocity(gains, p_i, goal, terms);
  const Eigen::Vector2d expected =
      0.5 * 2.0 * (n.v_mps - 2.0 * (p_i - n.p_m - n.d_m)) + 0.25 * (goal - p_i);
  EXPECT_NEAR((v - expected).norm(), 0.0, 1e-15);
  // With Eq. 1's normaliser the neighbour sum is divided by eta_i = 2.
  const ConsensusGains normalized{0.5, 0.25, 2.0, true};
  const Eigen::Vector2d vn = FormationVelocity(normalized, p_i, goal, terms);
  const Eigen::Vector2d expected_n =
      0.5 * (n.v_mps - 2.0 * (p_i - n.p_m - n.d_m)) + 0.25 * (goal - p_i);
  EXPECT_NEAR((vn - expected_n).norm(), 0.0, 1e-15);
}

TEST(ConsensusTest, NoNeighboursLeavesOnlyTheGoalTerm) {
  const ConsensusGains gains;
  const Eigen::Vector2d v = FormationVelocity(gains, {1.0, 1.0}, {3.0, -1.0}, {});
  EXPECT_NEAR((v - gains.beta * Eigen::Vector2d(2.0, -2.0)).norm(), 0.0, 1e-15);
}

TEST(ConsensusTest, ConvergesToOffsetsOnSpanningTreeGraphs) {
  const ConsensusGains gains{0.5, 0.0, 1.0, true};
  for (Topology t :
       {Topology::kLeaderFollower, Topology::kChain, Topology::kRing, Topology::kComplete}) {
    const std::vector<Eigen::Vector2d> p =
        Simulate(Graph::FromTopology(t, 4), gains, kOffsets, kStart, 400);
    EXPECT_LT(WorstOffsetError(p, kOffsets), 1e-6) << TopologyName(t);
  }
}

TEST(ConsensusTest, DoesNotConvergeOnADisconnectedGraph) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a(1, 0) = 1.0;  // 0 -> 1
  a(3, 2) = 1.0;  // 2 -> 3; nothing links the pairs
  const Graph g(a);
  ASSERT_FALSE(g.HasSpanningTree());
  const std::vector<Eigen::Vector2d> p = Simulate(g, {0.5, 0.0, 1.0, true}, kOffsets, kStart, 400);
  // Each pair reaches its own offset, but the pairs keep their initial (wrong) displacement.
  EXPECT_LT(((p[1] - p[0]) - (kOffsets[1] - kOffsets[0])).norm(), 1e-6);
  EXPECT_GT(WorstOffsetError(p, kOffsets), 0.5);
}

}  // namespace
}  // namespace swarm::core::control
