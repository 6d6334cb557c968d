#pragma once
/// Fully connected ReLU network (multi-layer perceptron) with batched forward and backward passes.
///
/// Layers: layer_sizes = {n_0 (input), n_1, ..., n_L (output)} defines L affine layers
///   z_l = W_l a_{l-1} + b_l,  a_l = ReLU(z_l) for l < L,  y = a_L = z_L (linear output),
/// with W_l of shape n_l x n_{l-1} and b_l of n_l x 1, a_0 = x.
///
/// Batches are COLUMN-MAJOR: a batch is a matrix of shape (features x batch), each column one
/// sample. x is n_0 x B, y is n_L x B, the BNL features phi(x) (last hidden layer) are
/// n_{L-1} x B.
///
/// Parameters live in one flat vector (Params()), layer after layer: W_1 (column-major), b_1,
/// W_2, b_2, ... . Gradients use the same layout, so optimisers, clipping and the DDS broadcast
/// all work on flat vectors. Scalar is float (training) or double (finite-difference tests);
/// both are instantiated in mlp.cpp.
///
/// Heap allocation happens only when a workspace meets a new batch size or network; a train step
/// with a fixed batch size allocates nothing.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/math/rng.hpp"
#include "core/math/sparse_binary.hpp"

namespace swarm::core::math {

/// Weight initialisation scheme for the affine layers.
enum class WeightInit {
  /// He/Kaiming uniform: W ~ U(-sqrt(6/fan_in), +sqrt(6/fan_in)) (variance 2/fan_in, for ReLU).
  kHeUniform,
  /// He/Kaiming normal: W ~ N(0, 2/fan_in).
  kHeNormal,
  /// Glorot/Xavier uniform: W ~ U(-sqrt(6/(fan_in+fan_out)), +sqrt(6/(fan_in+fan_out))).
  kGlorotUniform,
};

/// How Mlp::Initialize draws the parameters.
struct MlpInitConfig {
  /// Scheme for every layer's weights.
  WeightInit scheme{WeightInit::kHeUniform};
  /// Constant initial bias of the hidden units. A small positive value (e.g. 0.01-0.1) makes
  /// every ReLU start active, a guard against dead units (DESIGN.md §6); 0 is the classic choice.
  double hidden_bias{0.0};
  /// Constant initial bias of the output units.
  double output_bias{0.0};
  /// Multiplies the output layer's initial weights (1 = same scheme as the hidden layers;
  /// < 1 starts with small outputs).
  double output_weight_scale{1.0};
};

/// Flat, precision-independent export of a network: what goes over DDS and into checkpoints.
struct MlpParams {
  /// {n_0, ..., n_L}; at least two entries, all >= 1.
  std::vector<int> layer_sizes;
  /// All parameters in the flat layout described above (size = Mlp::NumParams()).
  std::vector<float> values;
};

/// Per-batch buffers of one forward/backward pass. Owned by the caller, reused across calls;
/// Forward resizes it when the batch size or the network shape changes.
template <typename Scalar>
struct MlpWorkspace {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// activations[l-1] = a_l (n_l x B) for l = 1..L; the last one is the network output y.
  std::vector<Matrix> activations;
  /// deltas[l-1] = dL/dz_l (n_l x B), filled by Backward.
  std::vector<Matrix> deltas;
  /// Scratch of BackwardSparseBinary (the minibatch regrouped by input).
  SparseBinaryTranspose sparse_transpose;

  /// Network output y (n_L x B) of the last Forward.
  const Matrix& Output() const { return activations.back(); }
  /// Last hidden layer a_{L-1} (n_{L-1} x B), the BNL features phi(x) of the last Forward.
  /// Requires a network with at least one hidden layer.
  const Matrix& Features() const { return activations[activations.size() - 2]; }
  /// Batch size of the last Forward (0 before any).
  Eigen::Index BatchSize() const { return activations.empty() ? 0 : activations.back().cols(); }
};

/// Layer sizes {input, hidden..., output}, the shape Mlp's constructor takes.
inline std::vector<int> MlpLayerSizes(int input, const std::vector<int>& hidden, int output) {
  std::vector<int> sizes{input};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(output);
  return sizes;
}

/// A ReLU MLP with linear output. See the file comment for shapes and layout.
template <typename Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix>;
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  using VectorMap = Eigen::Map<Vector>;
  using ConstVectorMap = Eigen::Map<const Vector>;
  using Workspace = MlpWorkspace<Scalar>;

  /// Network with all parameters zero. Throws std::invalid_argument unless layer_sizes has at
  /// least two entries, all >= 1.
  explicit Mlp(std::vector<int> layer_sizes);
  /// Network initialised by Initialize(init, rng).
  Mlp(std::vector<int> layer_sizes, const MlpInitConfig& init, Rng& rng);
  /// Network rebuilt from an export (exact for Scalar = float).
  explicit Mlp(const MlpParams& params);

  /// Redraws every parameter (weights by init.scheme, biases constant). Throws
  /// std::invalid_argument if a bias or the scale is not finite or the scale is negative.
  void Initialize(const MlpInitConfig& init, Rng& rng);

  /// {n_0, ..., n_L}.
  const std::vector<int>& LayerSizes() const { return layer_sizes_; }
  /// Number of affine layers L (= LayerSizes().size() - 1).
  int NumLayers() const { return static_cast<int>(layer_sizes_.size()) - 1; }
  /// n_0.
  int InputDim() const { return layer_sizes_.front(); }
  /// n_L.
  int OutputDim() const { return layer_sizes_.back(); }
  /// n_{L-1}, the size of the BNL feature vector phi(x). Throws std::logic_error if the
  /// network has no hidden layer.
  int FeatureDim() const;
  /// Total number of parameters (sum of n_l n_{l-1} + n_l).
  Eigen::Index NumParams() const { return params_.size(); }

  /// Weight W_l (n_l x n_{l-1}) of layer l in [1, L], a view into Params().
  ConstMatrixMap Weight(int layer) const;
  MatrixMap MutableWeight(int layer);
  /// Bias b_l (n_l x 1) of layer l in [1, L], a view into Params().
  ConstVectorMap Bias(int layer) const;
  VectorMap MutableBias(int layer);

  /// All parameters, flat (layout in the file comment). Optimisers step this vector.
  const Vector& Params() const { return params_; }
  Vector& MutableParams() { return params_; }

  /// Flat export (values cast to float).
  MlpParams Export() const;
  /// Overwrites the parameters from an export of a network with the same layer sizes. Throws
  /// std::invalid_argument if the sizes differ or a value is not finite.
  void Import(const MlpParams& params);

  /// Forward pass on a batch x (n_0 x B, B >= 1). Writes every layer's activations into *ws
  /// (read the result with ws->Output() and ws->Features()). Throws std::invalid_argument if
  /// x has the wrong number of rows or no columns.
  void Forward(const Eigen::Ref<const Matrix>& x, Workspace* ws) const;

  /// Forward pass through the hidden layers only: ws->Features() (n_{L-1} x B) is bit for bit
  /// what Forward(x, ws) gives, the output layer is skipped (ws->Output() is left stale and must
  /// not be read, nor Backward called). For a caller that needs phi(x) alone, e.g. a posterior
  /// refit: at 4 -> 64 -> 64 -> 102 the output layer is 60 % of the multiply-adds. Throws as
  /// Forward, and std::logic_error if the network has no hidden layer.
  void ForwardFeatures(const Eigen::Ref<const Matrix>& x, Workspace* ws) const;

  /// Backward pass for the batch of the last Forward(x, ws): given dl_dy = dL/dy (n_L x B),
  /// writes the parameter gradient dL/dtheta into *grad (resized to NumParams(); flat layout)
  /// and, if dl_dx is not null, the input gradient dL/dx (n_0 x B) into *dl_dx. x must be the
  /// batch passed to that Forward. The loss is whatever produced dl_dy: for a batch-mean loss,
  /// dl_dy already carries the 1/B factor. Throws std::invalid_argument on a size mismatch.
  void Backward(const Eigen::Ref<const Matrix>& x, const Eigen::Ref<const Matrix>& dl_dy,
                Workspace* ws, Vector* grad, Matrix* dl_dx = nullptr) const;

  /// Forward pass on a sparse binary batch (core/math/sparse_binary.hpp): `active` is nnz x B,
  /// column j the rows where input j is 1. Same activations as Forward on the dense 0/1 batch
  /// up to float summation order; the first layer costs nnz n_1 additions per sample instead
  /// of a dense n_0 n_1 GEMM column. Throws std::invalid_argument if B = 0 or an index is
  /// outside [0, n_0).
  void ForwardSparseBinary(const Eigen::Ref<const ActiveIndices>& active, Workspace* ws) const;

  /// Backward pass for the batch of the last ForwardSparseBinary(active, ws): the parameter
  /// gradient (as Backward, flat layout) into *grad; dL/dW_1 is scattered into the columns of
  /// the active inputs. No input gradient (the inputs are discrete). Throws
  /// std::invalid_argument on a size mismatch or an index outside [0, n_0).
  void BackwardSparseBinary(const Eigen::Ref<const ActiveIndices>& active,
                            const Eigen::Ref<const Matrix>& dl_dy, Workspace* ws,
                            Vector* grad) const;

 private:
  void CheckLayer(int layer) const;
  // Sizes ws for a batch of `batch` columns.
  void PrepareForward(Eigen::Index batch, Workspace* ws) const;
  // Adds b_1 and the ReLU to a_1 (already holding W_1 x), then runs layers 2..last.
  void FinishForward(int last, Workspace* ws) const;
  // a_1 = W_1 x (no bias yet), after the shape checks of Forward.
  void FirstLayerProduct(const Eigen::Ref<const Matrix>& x, Workspace* ws) const;
  // Checks shapes, then fills deltas and the gradients of layers L..2 and of b_1; leaves dL/dW_1
  // (and dL/dx) to the caller. Returns delta_1.
  const Matrix& BackwardToFirstLayer(Eigen::Index batch, int input_rows,
                                     const Eigen::Ref<const Matrix>& dl_dy, Workspace* ws,
                                     Vector* grad) const;

  std::vector<int> layer_sizes_;
  std::vector<Eigen::Index> offsets_;  // offsets_[l-1]: start of W_l in params_
  Vector params_;
};

/// Number of dead units in a layer's activations (units x batch): rows that are exactly zero on
/// every sample of the batch. For a ReLU layer these units pass no gradient on that batch.
template <typename Scalar>
int CountDeadUnits(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& activations);

/// Dead units per hidden layer (index l-1 for hidden layer l = 1..L-1) of the last Forward.
template <typename Scalar>
std::vector<int> DeadUnitsPerHiddenLayer(const MlpWorkspace<Scalar>& ws);

}  // namespace swarm::core::math
