#pragma once
/// The value network of the bootstrapped MDP baselines: K Q-heads on a shared torso
/// (Bootstrapped DQN, Osband et al. 2016, §3 and Fig. 1: shared layers, then K heads that each
/// have the shape of the rest of a DQN) and, for Bootstrapped IDS, one more head with a C51
/// output (Nikolov et al. 2019, §4: the return distribution that gives the aleatoric variance).
///
/// Layers, with hidden_sizes = {h_1, ..., h_n} (n >= 2; the paper's {64, 64}):
///   torso:       x (obs_dim) -> h_1 -> ... -> h_{n-1}, ReLU on every layer; f = torso(x)
///   Q-head k:    f -> h_n (ReLU) -> |A| linear outputs Q_k(x, .),       k = 0..K-1
///   C51 head:    f -> h_n (ReLU) -> |A| * atoms logits (optional), softmax per action block
/// so every path from x to an output has the same hidden layers as the single-network agents
/// (distributional_q_network.hpp), and the ensemble costs K + 1 copies of the last hidden layer.
///
/// Shapes: x is obs_dim x B (one observation per column); f is h_{n-1} x B; head k's output is
/// |A| x B; the C51 probabilities are (|A| atoms) x B with rows a*atoms .. a*atoms+atoms-1 of
/// column j action a's distribution for sample j (the layout of DistributionalQNetwork).
///
/// Parameters are a list of parts, each one math::Mlp: part 0 the torso, parts 1..K the Q-heads,
/// part K+1 the C51 head. Gradients come in the same list, so an optimiser or a test can address
/// one head's parameters alone.

#include <Eigen/Core>
#include <vector>

#include "core/math/categorical.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Network shape and initialisation. Defaults: paper §VII-B (two hidden layers of 64), the
/// initialisation of distributional_q_network.hpp; the support bounds are per task.
struct BootstrappedQNetworkConfig {
  /// {h_1, ..., h_n}, n >= 2: the first n-1 are the shared torso, h_n each head's own layer.
  std::vector<int> hidden_sizes{64, 64};
  /// A C51 head next to the Q-heads (Bootstrapped IDS needs it; Bootstrapped DQN does not).
  bool distributional_head{false};
  math::CategoricalSupport support{};
  /// He uniform for ReLU; a small positive hidden bias starts every unit active.
  math::MlpInitConfig init{math::WeightInit::kHeUniform, 0.01, 0.0, 1.0};
};

/// Throws std::invalid_argument if there are fewer than two hidden sizes, one is < 1, or the
/// support is bad.
void Validate(const BootstrappedQNetworkConfig& config);

/// Buffers of one batched forward (and backward) pass; sized on first use, reused after.
struct BootstrappedForward {
  math::MlpWorkspace<float> torso;
  /// f = ReLU(torso output), h_{n-1} x B: the input of every head.
  Eigen::MatrixXf features;
  /// One workspace per Q-head; heads[k].Output() is Q_k, |A| x B.
  std::vector<math::MlpWorkspace<float>> heads;
  math::MlpWorkspace<float> distributional;
  /// (|A| atoms) x B, per action a block of probabilities (empty without a C51 head).
  Eigen::MatrixXf probs;
  /// Backward scratch: dL/df of one head and the sum over heads, dL/d(torso output).
  Eigen::MatrixXf head_dl_df;
  Eigen::MatrixXf dl_df;

  /// Q_k(x_j, .) of the last Forward, |A| x 1.
  Eigen::Ref<const Eigen::VectorXf> HeadValues(int k, int j) const {
    return heads[static_cast<std::size_t>(k)].Output().col(j);
  }
};

class BootstrappedQNetwork {
 public:
  /// A new network with num_heads >= 1 Q-heads, parts drawn from init_rng in part order.
  /// Throws std::invalid_argument on bad sizes or config.
  BootstrappedQNetwork(int obs_dim, int num_actions, int num_heads,
                       const BootstrappedQNetworkConfig& config, math::Rng& init_rng);

  /// Forward pass on a batch x (obs_dim x B, B >= 1): features, every head's Q-values and, with
  /// a C51 head, its probabilities.
  void Forward(const Eigen::Ref<const Eigen::MatrixXf>& x, BootstrappedForward* out) const;

  /// Backward pass for the batch of the last Forward(x, out). dl_dq is (K |A|) x B: rows
  /// k|A| .. k|A|+|A|-1 are dL/dQ_k. dl_dlogits is (|A| atoms) x B for the C51 head (ignored
  /// without one; pass an empty matrix). Writes one gradient per part into *grads (resized to
  /// NumParts(); each has its part's flat layout). Throws std::invalid_argument on a shape
  /// mismatch.
  void Backward(const Eigen::Ref<const Eigen::MatrixXf>& x,
                const Eigen::Ref<const Eigen::MatrixXf>& dl_dq,
                const Eigen::Ref<const Eigen::MatrixXf>& dl_dlogits, BootstrappedForward* out,
                std::vector<Eigen::VectorXf>* grads) const;

  /// Action a's C51 probabilities for sample j of the last Forward into `out` (needs the head).
  Eigen::Ref<const Eigen::VectorXf> Probs(const BootstrappedForward& out, int a, int j) const {
    return out.probs.col(j).segment(static_cast<Eigen::Index>(a) * support_.atoms, support_.atoms);
  }

  int ObsDim() const { return parts_.front().InputDim(); }
  int NumActions() const { return num_actions_; }
  int NumHeads() const { return num_heads_; }
  bool HasDistributionalHead() const { return distributional_; }
  const math::CategoricalSupport& Support() const { return support_; }

  /// Parts: 0 the torso, 1 + k Q-head k, NumHeads() + 1 the C51 head (if any).
  int NumParts() const { return static_cast<int>(parts_.size()); }
  static int HeadPart(int k) { return 1 + k; }
  const math::Mlp<float>& Part(int i) const { return parts_[static_cast<std::size_t>(i)]; }
  math::Mlp<float>& MutablePart(int i) { return parts_[static_cast<std::size_t>(i)]; }

 private:
  int num_actions_;
  int num_heads_;
  bool distributional_;
  math::CategoricalSupport support_;
  std::vector<math::Mlp<float>> parts_;
};

/// Mean and variance over the heads of every action: values is |A| x K (column k = Q_k(x, .)),
///   mean_a = (1/K) sum_k Q_k(x, a),   variance_a = (1/K) sum_k (Q_k(x, a) - mean_a)^2
/// (the ensemble's epistemic estimate, Nikolov et al. 2019, §4). *mean and *variance are
/// resized to |A|. Throws std::invalid_argument if values is empty.
void EnsembleStatistics(const Eigen::Ref<const Eigen::MatrixXf>& values, Eigen::VectorXd* mean,
                        Eigen::VectorXd* variance);

/// Copies every head's Q-values of sample j of the last Forward into *values (|A| x K, resized).
void GatherHeadValues(const BootstrappedForward& out, int j, Eigen::MatrixXf* values);

}  // namespace swarm::core::learning
