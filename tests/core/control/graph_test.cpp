#include "core/control/graph.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm::core::control {
namespace {

TEST(GraphTest, NamedTopologiesHaveTheDocumentedEdges) {
  const Graph complete = Graph::FromTopology(Topology::kComplete, 4);
  EXPECT_EQ(complete.InNeighbours(2), (std::vector<int>{0, 1, 3}));
  const Graph ring = Graph::FromTopology(Topology::kRing, 5);
  EXPECT_EQ(ring.InNeighbours(0), (std::vector<int>{1, 4}));
  const Graph chain = Graph::FromTopology(Topology::kChain, 4);
  EXPECT_TRUE(chain.InNeighbours(0).empty());
  EXPECT_EQ(chain.InNeighbours(3), (std::vector<int>{2}));
  const Graph star = Graph::FromTopology(Topology::kLeaderFollower, 4);
  EXPECT_TRUE(star.InNeighbours(0).empty());
  for (int i = 1; i < 4; ++i) EXPECT_EQ(star.InNeighbours(i), (std::vector<int>{0}));
  EXPECT_THROW(Graph::FromTopology(Topology::kCustom, 3), std::invalid_argument);
}

TEST(GraphTest, LaplacianRowsSumToZeroAndDiagonalIsInDegree) {
  Eigen::MatrixXd a(3, 3);
  a << 0, 2, 0, 0.5, 0, 1, 0, 3, 0;
  const Graph g(a);
  const Eigen::MatrixXd l = g.Laplacian();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(l.row(i).sum(), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(l(i, i), g.InDegree(i));
  }
  EXPECT_DOUBLE_EQ(l(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(l(1, 0), -0.5);
}

TEST(GraphTest, SpanningTreeCheck) {
  for (Topology t :
       {Topology::kComplete, Topology::kRing, Topology::kChain, Topology::kLeaderFollower}) {
    EXPECT_TRUE(Graph::FromTopology(t, 6).HasSpanningTree()) << TopologyName(t);
  }
  // Two disconnected pairs: no node reaches every other.
  Eigen::MatrixXd split = Eigen::MatrixXd::Zero(4, 4);
  split(1, 0) = split(0, 1) = split(3, 2) = split(2, 3) = 1.0;
  EXPECT_FALSE(Graph(split).HasSpanningTree());
  // Two roots feeding one node: 0 -> 2 <- 1; neither root reaches the other.
  Eigen::MatrixXd two_roots = Eigen::MatrixXd::Zero(3, 3);
  two_roots(2, 0) = two_roots(2, 1) = 1.0;
  EXPECT_FALSE(Graph(two_roots).HasSpanningTree());
  // Direction matters: a_ij > 0 means j -> i. Row 1 uses 0, row 2 uses 1: 0 -> 1 -> 2.
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(3, 3);
  path(1, 0) = path(2, 1) = 1.0;
  EXPECT_TRUE(Graph(path).HasSpanningTree());
  EXPECT_TRUE(Graph(Eigen::MatrixXd::Zero(1, 1)).HasSpanningTree());
}

TEST(GraphTest, RejectsBadAdjacency) {
  EXPECT_THROW(Graph(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  Eigen::MatrixXd neg = Eigen::MatrixXd::Zero(2, 2);
  neg(0, 1) = -1.0;
  EXPECT_THROW(Graph{neg}, std::invalid_argument);
  Eigen::MatrixXd diag = Eigen::MatrixXd::Zero(2, 2);
  diag(0, 0) = 1.0;
  EXPECT_THROW(Graph{diag}, std::invalid_argument);
}

TEST(GraphTest, TopologyNamesRoundTrip) {
  for (Topology t : {Topology::kComplete, Topology::kRing, Topology::kChain,
                     Topology::kLeaderFollower, Topology::kCustom}) {
    EXPECT_EQ(TopologyFromName(TopologyName(t)), t);
  }
  EXPECT_FALSE(TopologyFromName("star").has_value());
}

}  // namespace
}  // namespace swarm::core::control
