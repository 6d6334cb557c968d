#pragma once
/// Directed weighted communication graph of one formation (paper §III-A).
///
/// Nodes are the robots of a formation, indexed 0..n-1 (local indices). The weighted adjacency
/// matrix A = [a_ij] follows DESIGN.md §6: a_ij > 0 iff (j, i) is an edge, i.e. robot i receives
/// robot j's state (j is an in-neighbour of i, j in N_i). The Laplacian is l_ii = sum_j a_ij,
/// l_ij = -a_ij (i != j).

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::core::control {

/// Named topologies. Local index 0 is the leader / root where one exists.
enum class Topology {
  kComplete,        ///< every robot receives every other robot (a_ij = 1, i != j)
  kRing,            ///< bidirectional ring: i receives i-1 and i+1 (mod n); n = 2 is one pair
  kChain,           ///< directed path 0 -> 1 -> ... -> n-1 (a_{i,i-1} = 1): a spanning tree
  kLeaderFollower,  ///< star rooted at 0: every follower i > 0 receives the leader (a_i0 = 1)
  kCustom,          ///< adjacency given explicitly
};

/// "complete", "ring", "chain", "leader_follower", "custom"; nullopt for anything else.
std::optional<Topology> TopologyFromName(std::string_view name);
/// Inverse of TopologyFromName.
std::string_view TopologyName(Topology topology);

class Graph {
 public:
  /// Graph from an explicit n x n adjacency (a_ij >= 0, finite, zero diagonal, n >= 1).
  /// Throws std::invalid_argument otherwise.
  explicit Graph(Eigen::MatrixXd adjacency);

  /// Graph of a named topology with unit weights on n >= 1 nodes. kCustom is rejected
  /// (std::invalid_argument): use the adjacency constructor.
  static Graph FromTopology(Topology topology, int n);

  /// Number of nodes n.
  int Size() const { return static_cast<int>(adjacency_.rows()); }
  /// a_ij: weight with which node i uses node j's state (0 if (j, i) is not an edge).
  double Weight(int i, int j) const { return adjacency_(i, j); }
  /// The n x n adjacency matrix A.
  const Eigen::MatrixXd& Adjacency() const { return adjacency_; }
  /// N_i: the nodes j with a_ij > 0, ascending. Throws std::out_of_range for a bad i.
  std::vector<int> InNeighbours(int i) const;
  /// eta_i = sum_j a_ij (the in-degree; Eq. 1's normaliser).
  double InDegree(int i) const;
  /// L = D - A with D = diag(eta_i) (paper §III-A).
  Eigen::MatrixXd Laplacian() const;
  /// True iff some node has a directed path to every other node (paper §III-A); the condition
  /// under which the consensus law of Eq. 1 / Eq. 13 reaches the formation.
  bool HasSpanningTree() const;

 private:
  Eigen::MatrixXd adjacency_;
};

}  // namespace swarm::core::control
