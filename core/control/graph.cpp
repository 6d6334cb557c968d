#include "core/control/graph.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarm::core::control {

std::optional<Topology> TopologyFromName(std::string_view name) {
  if (name == "complete") return Topology::kComplete;
  if (name == "ring") return Topology::kRing;
  if (name == "chain") return Topology::kChain;
  if (name == "leader_follower") return Topology::kLeaderFollower;
  if (name == "custom") return Topology::kCustom;
  return std::nullopt;
}

std::string_view TopologyName(Topology topology) {
  switch (topology) {
    case Topology::kComplete:
      return "complete";
    case Topology::kRing:
      return "ring";
    case Topology::kChain:
      return "chain";
    case Topology::kLeaderFollower:
      return "leader_follower";
    case Topology::kCustom:
      return "custom";
  }
  return "custom";
}

Graph::Graph(Eigen::MatrixXd adjacency) : adjacency_(std::move(adjacency)) {
  if (adjacency_.rows() < 1 || adjacency_.rows() != adjacency_.cols()) {
    throw std::invalid_argument("Graph: adjacency must be a non-empty square matrix");
  }
  for (Eigen::Index i = 0; i < adjacency_.rows(); ++i) {
    for (Eigen::Index j = 0; j < adjacency_.cols(); ++j) {
      const double a = adjacency_(i, j);
      if (!std::isfinite(a) || a < 0.0) {
        throw std::invalid_argument("Graph: a_" + std::to_string(i) + std::to_string(j) +
                                    " must be finite and >= 0");
      }
      if (i == j && a != 0.0) throw std::invalid_argument("Graph: diagonal must be zero");
    }
  }
}

Graph Graph::FromTopology(Topology topology, int n) {
  if (n < 1) throw std::invalid_argument("Graph::FromTopology: n must be >= 1");
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  switch (topology) {
    case Topology::kComplete:
      a.setOnes();
      a.diagonal().setZero();
      break;
    case Topology::kRing:
      // Both directions; for n = 2 the two neighbours coincide, so one pair of edges remains.
      for (int i = 0; i < n && n > 1; ++i) {
        a(i, (i + 1) % n) = 1.0;
        a(i, (i + n - 1) % n) = 1.0;
      }
      break;
    case Topology::kChain:
      for (int i = 1; i < n; ++i) a(i, i - 1) = 1.0;
      break;
    case Topology::kLeaderFollower:
      for (int i = 1; i < n; ++i) a(i, 0) = 1.0;
      break;
    case Topology::kCustom:
      throw std::invalid_argument("Graph::FromTopology: custom needs an explicit adjacency");
  }
  return Graph(std::move(a));
}

std::vector<int> Graph::InNeighbours(int i) const {
  if (i < 0 || i >= Size()) throw std::out_of_range("Graph::InNeighbours: bad node index");
  std::vector<int> out;
  for (int j = 0; j < Size(); ++j) {
    if (adjacency_(i, j) > 0.0) out.push_back(j);
  }
  return out;
}

double Graph::InDegree(int i) const {
  if (i < 0 || i >= Size()) throw std::out_of_range("Graph::InDegree: bad node index");
  return adjacency_.row(i).sum();
}

Eigen::MatrixXd Graph::Laplacian() const {
  Eigen::MatrixXd l = -adjacency_;
  l.diagonal() = adjacency_.rowwise().sum();
  return l;
}

bool Graph::HasSpanningTree() const {
  const int n = Size();
  // Information flows from j to i when a_ij > 0. A root reaches everyone iff a search from it
  // along those edges visits all nodes; n is small (a formation), so O(n^3) is fine.
  for (int root = 0; root < n; ++root) {
    std::vector<bool> seen(n, false);
    std::vector<int> stack{root};
    seen[root] = true;
    int visited = 1;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      for (int i = 0; i < n; ++i) {
        if (!seen[i] && adjacency_(i, j) > 0.0) {
          seen[i] = true;
          ++visited;
          stack.push_back(i);
        }
      }
    }
    if (visited == n) return true;
  }
  return false;
}

}  // namespace swarm::core::control
