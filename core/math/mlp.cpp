#include "core/math/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarm::core::math {
namespace {

void CheckLayerSizes(const std::vector<int>& sizes) {
  if (sizes.size() < 2) {
    throw std::invalid_argument("Mlp: layer_sizes needs at least an input and an output size");
  }
  for (int n : sizes) {
    if (n < 1) throw std::invalid_argument("Mlp: every layer size must be >= 1");
  }
}

// Batch columns per GEMM call for an operand with `rows` rows: keeps the packed block at <= 64 KB,
// inside Eigen's stack buffer. Whole-batch products heap-allocate their packing blocks, and
// glibc hands those back to the OS on free, so every call paid fresh page faults.
template <typename Scalar>
Eigen::Index ChunkColumns(Eigen::Index rows) {
  const Eigen::Index elements = Eigen::Index{65536} / static_cast<Eigen::Index>(sizeof(Scalar));
  return std::max<Eigen::Index>(16, elements / std::max<Eigen::Index>(rows, 1));
}

// Layers with at most this many output units (e.g. one output per bandit action) multiply row
// by row with matrix-vector products: on 117 -> 50 -> 2 with a batch of 512 the output layer's
// forward and weight gradient took 4.8 and 7.8 us as GEMMs, 3.2 and 2.5 us row by row.
constexpr Eigen::Index kFewRows = 4;

// Gives `m` the shape rows x cols; Eigen reallocates only if the total size changes.
template <typename M>
void EnsureShape(M* m, Eigen::Index rows, Eigen::Index cols) {
  if (m->rows() != rows || m->cols() != cols) m->resize(rows, cols);
}

}  // namespace

template <typename Scalar>
Mlp<Scalar>::Mlp(std::vector<int> layer_sizes) : layer_sizes_(std::move(layer_sizes)) {
  CheckLayerSizes(layer_sizes_);
  Eigen::Index total = 0;
  for (int l = 1; l <= NumLayers(); ++l) {
    offsets_.push_back(total);
    const Eigen::Index rows = layer_sizes_[l];
    const Eigen::Index cols = layer_sizes_[l - 1];
    total += rows * cols + rows;
  }
  params_ = Vector::Zero(total);
}

template <typename Scalar>
Mlp<Scalar>::Mlp(std::vector<int> layer_sizes, const MlpInitConfig& init, Rng& rng)
    : Mlp(std::move(layer_sizes)) {
  Initialize(init, rng);
}

template <typename Scalar>
Mlp<Scalar>::Mlp(const MlpParams& params) : Mlp(params.layer_sizes) {
  Import(params);
}

template <typename Scalar>
void Mlp<Scalar>::Initialize(const MlpInitConfig& init, Rng& rng) {
  if (!std::isfinite(init.hidden_bias) || !std::isfinite(init.output_bias)) {
    throw std::invalid_argument("Mlp::Initialize: biases must be finite");
  }
  if (!std::isfinite(init.output_weight_scale) || init.output_weight_scale < 0.0) {
    throw std::invalid_argument("Mlp::Initialize: output_weight_scale must be finite and >= 0");
  }
  for (int l = 1; l <= NumLayers(); ++l) {
    const double fan_in = layer_sizes_[l - 1];
    const double fan_out = layer_sizes_[l];
    const double scale = (l == NumLayers()) ? init.output_weight_scale : 1.0;
    MatrixMap w = MutableWeight(l);
    // Draws go column by column (the storage order), so a seed fixes every weight.
    switch (init.scheme) {
      case WeightInit::kHeUniform: {
        const double bound = std::sqrt(6.0 / fan_in);
        std::uniform_real_distribution<double> dist(-bound, bound);
        for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = Scalar(scale * dist(rng));
        break;
      }
      case WeightInit::kHeNormal: {
        std::normal_distribution<double> dist(0.0, std::sqrt(2.0 / fan_in));
        for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = Scalar(scale * dist(rng));
        break;
      }
      case WeightInit::kGlorotUniform: {
        const double bound = std::sqrt(6.0 / (fan_in + fan_out));
        std::uniform_real_distribution<double> dist(-bound, bound);
        for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = Scalar(scale * dist(rng));
        break;
      }
    }
    const double bias = (l == NumLayers()) ? init.output_bias : init.hidden_bias;
    MutableBias(l).setConstant(Scalar(bias));
  }
}

template <typename Scalar>
int Mlp<Scalar>::FeatureDim() const {
  if (NumLayers() < 2) throw std::logic_error("Mlp::FeatureDim: the network has no hidden layer");
  return layer_sizes_[layer_sizes_.size() - 2];
}

template <typename Scalar>
void Mlp<Scalar>::CheckLayer(int layer) const {
  if (layer < 1 || layer > NumLayers()) {
    throw std::out_of_range("Mlp: layer " + std::to_string(layer) + " not in [1, " +
                            std::to_string(NumLayers()) + "]");
  }
}

template <typename Scalar>
typename Mlp<Scalar>::ConstMatrixMap Mlp<Scalar>::Weight(int layer) const {
  CheckLayer(layer);
  return ConstMatrixMap(params_.data() + offsets_[layer - 1], layer_sizes_[layer],
                        layer_sizes_[layer - 1]);
}

template <typename Scalar>
typename Mlp<Scalar>::MatrixMap Mlp<Scalar>::MutableWeight(int layer) {
  CheckLayer(layer);
  return MatrixMap(params_.data() + offsets_[layer - 1], layer_sizes_[layer],
                   layer_sizes_[layer - 1]);
}

template <typename Scalar>
typename Mlp<Scalar>::ConstVectorMap Mlp<Scalar>::Bias(int layer) const {
  CheckLayer(layer);
  const Eigen::Index start =
      offsets_[layer - 1] + Eigen::Index{layer_sizes_[layer]} * layer_sizes_[layer - 1];
  return ConstVectorMap(params_.data() + start, layer_sizes_[layer]);
}

template <typename Scalar>
typename Mlp<Scalar>::VectorMap Mlp<Scalar>::MutableBias(int layer) {
  CheckLayer(layer);
  const Eigen::Index start =
      offsets_[layer - 1] + Eigen::Index{layer_sizes_[layer]} * layer_sizes_[layer - 1];
  return VectorMap(params_.data() + start, layer_sizes_[layer]);
}

template <typename Scalar>
MlpParams Mlp<Scalar>::Export() const {
  MlpParams out;
  out.layer_sizes = layer_sizes_;
  out.values.resize(static_cast<std::size_t>(params_.size()));
  for (Eigen::Index i = 0; i < params_.size(); ++i) {
    out.values[static_cast<std::size_t>(i)] = static_cast<float>(params_(i));
  }
  return out;
}

template <typename Scalar>
void Mlp<Scalar>::Import(const MlpParams& params) {
  if (params.layer_sizes != layer_sizes_) {
    throw std::invalid_argument("Mlp::Import: layer sizes differ from this network's");
  }
  if (params.values.size() != static_cast<std::size_t>(params_.size())) {
    throw std::invalid_argument("Mlp::Import: expected " + std::to_string(params_.size()) +
                                " values, got " + std::to_string(params.values.size()));
  }
  for (float v : params.values) {
    if (!std::isfinite(v)) throw std::invalid_argument("Mlp::Import: non-finite parameter");
  }
  for (Eigen::Index i = 0; i < params_.size(); ++i) {
    params_(i) = static_cast<Scalar>(params.values[static_cast<std::size_t>(i)]);
  }
}

template <typename Scalar>
void Mlp<Scalar>::PrepareForward(Eigen::Index batch, Workspace* ws) const {
  if (batch < 1) throw std::invalid_argument("Mlp::Forward: empty batch");
  ws->activations.resize(static_cast<std::size_t>(NumLayers()));
  for (int l = 1; l <= NumLayers(); ++l) {
    EnsureShape(&ws->activations[static_cast<std::size_t>(l - 1)], layer_sizes_[l], batch);
  }
}

template <typename Scalar>
void Mlp<Scalar>::FinishForward(int last, Workspace* ws) const {
  const int num_layers = NumLayers();
  for (int l = 1; l <= last; ++l) {
    Matrix& a = ws->activations[static_cast<std::size_t>(l - 1)];
    if (l > 1) {
      const Matrix& a_prev = ws->activations[static_cast<std::size_t>(l - 2)];
      const ConstMatrixMap w = Weight(l);
      if (a.rows() <= kFewRows) {
        // One vector-matrix product per output row (see kFewRows).
        for (Eigen::Index i = 0; i < a.rows(); ++i) a.row(i).noalias() = w.row(i) * a_prev;
      } else {
        for (Eigen::Index c = 0; c < a.cols(); c += ChunkColumns<Scalar>(a_prev.rows())) {
          const Eigen::Index len = std::min(ChunkColumns<Scalar>(a_prev.rows()), a.cols() - c);
          a.middleCols(c, len).noalias() = w * a_prev.middleCols(c, len);
        }
      }
    }
    a.colwise() += Bias(l);
    if (l < num_layers) a = a.cwiseMax(Scalar(0));
  }
}

template <typename Scalar>
void Mlp<Scalar>::FirstLayerProduct(const Eigen::Ref<const Matrix>& x, Workspace* ws) const {
  if (x.rows() != InputDim()) {
    throw std::invalid_argument("Mlp::Forward: x has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(InputDim()));
  }
  PrepareForward(x.cols(), ws);
  Matrix& a1 = ws->activations.front();
  const ConstMatrixMap w = Weight(1);
  const Eigen::Index chunk = ChunkColumns<Scalar>(x.rows());
  for (Eigen::Index c = 0; c < x.cols(); c += chunk) {
    const Eigen::Index len = std::min(chunk, x.cols() - c);
    a1.middleCols(c, len).noalias() = w * x.middleCols(c, len);
  }
}

template <typename Scalar>
void Mlp<Scalar>::Forward(const Eigen::Ref<const Matrix>& x, Workspace* ws) const {
  FirstLayerProduct(x, ws);
  FinishForward(NumLayers(), ws);
}

template <typename Scalar>
void Mlp<Scalar>::ForwardFeatures(const Eigen::Ref<const Matrix>& x, Workspace* ws) const {
  FeatureDim();  // throws std::logic_error without a hidden layer
  FirstLayerProduct(x, ws);
  FinishForward(NumLayers() - 1, ws);
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::BackwardToFirstLayer(
    Eigen::Index batch, int input_rows, const Eigen::Ref<const Matrix>& dl_dy, Workspace* ws,
    Vector* grad) const {
  const int num_layers = NumLayers();
  if (ws->activations.size() != static_cast<std::size_t>(num_layers) || ws->BatchSize() != batch ||
      input_rows != InputDim()) {
    throw std::invalid_argument("Mlp::Backward: x does not match the workspace's last Forward");
  }
  if (dl_dy.rows() != OutputDim() || dl_dy.cols() != batch) {
    throw std::invalid_argument("Mlp::Backward: dl_dy must be output_dim x batch");
  }
  if (grad->size() != params_.size()) grad->resize(params_.size());
  ws->deltas.resize(static_cast<std::size_t>(num_layers));
  for (int l = 1; l <= num_layers; ++l) {
    EnsureShape(&ws->deltas[static_cast<std::size_t>(l - 1)], layer_sizes_[l], batch);
  }
  ws->deltas.back() = dl_dy;
  for (int l = num_layers; l >= 1; --l) {
    const Matrix& delta = ws->deltas[static_cast<std::size_t>(l - 1)];
    const Eigen::Index rows = layer_sizes_[l];
    const Eigen::Index cols = layer_sizes_[l - 1];
    // dL/db_l = delta_l 1 (sum over the batch).
    VectorMap(grad->data() + offsets_[l - 1] + rows * cols, rows).noalias() = delta.rowwise().sum();
    if (l == 1) break;
    // dL/dW_l = delta_l a_{l-1}', accumulated over batch chunks (see ChunkColumns).
    MatrixMap grad_w(grad->data() + offsets_[l - 1], rows, cols);
    const Matrix& a_prev = ws->activations[static_cast<std::size_t>(l - 2)];
    if (rows <= kFewRows) {
      // One matrix-vector product per row: a GEMM with so few rows is mostly packing overhead.
      for (Eigen::Index i = 0; i < rows; ++i) {
        grad_w.row(i).transpose().noalias() = a_prev * delta.row(i).transpose();
      }
    } else {
      grad_w.setZero();
      const Eigen::Index chunk = ChunkColumns<Scalar>(std::max(rows, cols));
      for (Eigen::Index c = 0; c < batch; c += chunk) {
        const Eigen::Index len = std::min(chunk, batch - c);
        grad_w.noalias() += delta.middleCols(c, len) * a_prev.middleCols(c, len).transpose();
      }
    }
    // delta_{l-1} = (W_l' delta_l) .* ReLU'(z_{l-1}); ReLU' is read off a_{l-1} > 0.
    Matrix& prev = ws->deltas[static_cast<std::size_t>(l - 2)];
    const ConstMatrixMap w = Weight(l);
    for (Eigen::Index c = 0; c < batch; c += ChunkColumns<Scalar>(rows)) {
      const Eigen::Index len = std::min(ChunkColumns<Scalar>(rows), batch - c);
      prev.middleCols(c, len).noalias() = w.transpose() * delta.middleCols(c, len);
    }
    // A plain loop: Eigen's bool-to-Scalar cast of the comparison does not vectorise and was
    // ~10x slower (15 us on a 50 x 512 batch).
    Scalar* p = prev.data();
    const Scalar* a = a_prev.data();
    for (Eigen::Index i = 0; i < prev.size(); ++i) p[i] = a[i] > Scalar(0) ? p[i] : Scalar(0);
  }
  return ws->deltas.front();
}

template <typename Scalar>
void Mlp<Scalar>::Backward(const Eigen::Ref<const Matrix>& x, const Eigen::Ref<const Matrix>& dl_dy,
                           Workspace* ws, Vector* grad, Matrix* dl_dx) const {
  const Matrix& delta = BackwardToFirstLayer(x.cols(), static_cast<int>(x.rows()), dl_dy, ws, grad);
  const Eigen::Index batch = x.cols();
  MatrixMap grad_w(grad->data() + offsets_[0], layer_sizes_[1], layer_sizes_[0]);
  grad_w.setZero();
  const Eigen::Index chunk = ChunkColumns<Scalar>(std::max<Eigen::Index>(x.rows(), delta.rows()));
  for (Eigen::Index c = 0; c < batch; c += chunk) {
    const Eigen::Index len = std::min(chunk, batch - c);
    grad_w.noalias() += delta.middleCols(c, len) * x.middleCols(c, len).transpose();
  }
  if (dl_dx != nullptr) {
    EnsureShape(dl_dx, InputDim(), batch);
    const ConstMatrixMap w = Weight(1);
    for (Eigen::Index c = 0; c < batch; c += ChunkColumns<Scalar>(delta.rows())) {
      const Eigen::Index len = std::min(ChunkColumns<Scalar>(delta.rows()), batch - c);
      dl_dx->middleCols(c, len).noalias() = w.transpose() * delta.middleCols(c, len);
    }
  }
}

template <typename Scalar>
void Mlp<Scalar>::ForwardSparseBinary(const Eigen::Ref<const ActiveIndices>& active,
                                      Workspace* ws) const {
  CheckActiveIndices(active, InputDim(), "Mlp::ForwardSparseBinary");
  PrepareForward(active.cols(), ws);
  SparseBinaryProduct<Scalar>(Weight(1), active, ws->activations.front());
  FinishForward(NumLayers(), ws);
}

template <typename Scalar>
void Mlp<Scalar>::BackwardSparseBinary(const Eigen::Ref<const ActiveIndices>& active,
                                       const Eigen::Ref<const Matrix>& dl_dy, Workspace* ws,
                                       Vector* grad) const {
  CheckActiveIndices(active, InputDim(), "Mlp::BackwardSparseBinary");
  const Matrix& delta = BackwardToFirstLayer(active.cols(), InputDim(), dl_dy, ws, grad);
  MatrixMap grad_w(grad->data() + offsets_[0], layer_sizes_[1], layer_sizes_[0]);
  SparseBinaryOuterProduct<Scalar>(delta, active, &ws->sparse_transpose, grad_w);
}

template <typename Scalar>
int CountDeadUnits(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& activations) {
  int dead = 0;
  for (Eigen::Index i = 0; i < activations.rows(); ++i) {
    if ((activations.row(i).array() == Scalar(0)).all()) ++dead;
  }
  return dead;
}

template <typename Scalar>
std::vector<int> DeadUnitsPerHiddenLayer(const MlpWorkspace<Scalar>& ws) {
  std::vector<int> dead;
  for (std::size_t l = 0; l + 1 < ws.activations.size(); ++l) {
    dead.push_back(CountDeadUnits<Scalar>(ws.activations[l]));
  }
  return dead;
}

template class Mlp<float>;
template class Mlp<double>;
template int CountDeadUnits<float>(const Eigen::Ref<const Eigen::MatrixXf>&);
template int CountDeadUnits<double>(const Eigen::Ref<const Eigen::MatrixXd>&);
template std::vector<int> DeadUnitsPerHiddenLayer<float>(const MlpWorkspace<float>&);
template std::vector<int> DeadUnitsPerHiddenLayer<double>(const MlpWorkspace<double>&);

}  // namespace swarm::core::math
