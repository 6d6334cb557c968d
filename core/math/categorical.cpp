#include "core/math/categorical.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::core::math {

void Validate(const CategoricalSupport& support) {
  if (support.atoms < 2) throw std::invalid_argument("CategoricalSupport: atoms must be >= 2");
  if (!std::isfinite(support.v_min) || !std::isfinite(support.v_max) ||
      !(support.v_min < support.v_max)) {
    throw std::invalid_argument("CategoricalSupport: need finite v_min < v_max");
  }
}

void SoftmaxInPlace(Eigen::Ref<Eigen::VectorXf> logits) {
  const float shift = logits.maxCoeff();
  logits = (logits.array() - shift).exp();
  logits /= logits.sum();
}

double CategoricalMean(const CategoricalSupport& support,
                       const Eigen::Ref<const Eigen::VectorXf>& p) {
  double mean = 0.0;
  for (int i = 0; i < support.atoms; ++i) mean += static_cast<double>(p[i]) * support.Atom(i);
  return mean;
}

void CategoricalMeans(const CategoricalSupport& support,
                      const Eigen::Ref<const Eigen::VectorXf>& probs, int blocks,
                      Eigen::Ref<Eigen::VectorXd> means) {
  const int k = support.atoms;
  if (blocks < 0 || probs.size() != static_cast<Eigen::Index>(blocks) * k ||
      means.size() != blocks) {
    throw std::invalid_argument("CategoricalMeans: need probs of blocks * K and means of blocks");
  }
  // Each block's sum runs over the atoms in order, as in CategoricalMean, with the same z_i; the
  // loop over the blocks inside it only interleaves independent sums. Eight at a time keeps the
  // sums in registers.
  constexpr int kLanes = 8;
  for (int first = 0; first < blocks; first += kLanes) {
    const int lanes = std::min(kLanes, blocks - first);
    double sum[kLanes] = {};
    const float* p = probs.data() + static_cast<Eigen::Index>(first) * k;
    for (int i = 0; i < k; ++i) {
      const double z = support.Atom(i);
      for (int b = 0; b < lanes; ++b) sum[b] += static_cast<double>(p[b * k + i]) * z;
    }
    for (int b = 0; b < lanes; ++b) means[first + b] = sum[b];
  }
}

double CategoricalVariance(const CategoricalSupport& support,
                           const Eigen::Ref<const Eigen::VectorXf>& p) {
  const double mean = CategoricalMean(support, p);
  double var = 0.0;
  for (int i = 0; i < support.atoms; ++i) {
    const double d = support.Atom(i) - mean;
    var += static_cast<double>(p[i]) * d * d;
  }
  return var;
}

void ProjectBellmanTarget(const CategoricalSupport& support, double reward, double discount,
                          const Eigen::Ref<const Eigen::VectorXf>& p_next, Eigen::VectorXf* m) {
  const int k = support.atoms;
  if (p_next.size() != k) throw std::invalid_argument("ProjectBellmanTarget: p_next has wrong size");
  if (!std::isfinite(reward) || !std::isfinite(discount) || discount < 0.0) {
    throw std::invalid_argument("ProjectBellmanTarget: reward and discount must be finite, "
                                "discount >= 0");
  }
  m->setZero(k);
  const double dz = support.Delta();
  // Bellemare et al. 2017, Algorithm 1: Tz_j clipped to the support, then split between the
  // atoms l = floor(b) and u = ceil(b) around its position b on the atom grid. Two passes over
  // chunks of atoms: the positions and weights (independent per atom, so they vectorise), then
  // the scatter in atom order, which adds to *m exactly what one fused loop added, in the same
  // order. When b lands on an atom (l = u) the whole mass goes to l: weight 1 there, 0 at u.
  constexpr int kChunk = 64;
  double lower_weight[kChunk];
  double upper_weight[kChunk];
  int lower[kChunk];
  int upper[kChunk];
  const double last = static_cast<double>(k - 1);
  for (int start = 0; start < k; start += kChunk) {
    const int len = std::min(kChunk, k - start);
    for (int c = 0; c < len; ++c) {
      const double tz =
          std::clamp(reward + discount * support.Atom(start + c), support.v_min, support.v_max);
      const double b = std::clamp((tz - support.v_min) / dz, 0.0, last);
      const double l = std::floor(b);
      const double u = std::ceil(b);
      const bool on_atom = l == u;
      lower[c] = static_cast<int>(l);
      upper[c] = static_cast<int>(u);
      lower_weight[c] = on_atom ? 1.0 : u - b;
      upper_weight[c] = on_atom ? 0.0 : b - l;
    }
    for (int c = 0; c < len; ++c) {
      const double mass = p_next[start + c];
      (*m)[lower[c]] += static_cast<float>(mass * lower_weight[c]);
      (*m)[upper[c]] += static_cast<float>(mass * upper_weight[c]);
    }
  }
}

float SoftmaxCrossEntropy(const Eigen::Ref<const Eigen::VectorXf>& logits,
                          const Eigen::Ref<const Eigen::VectorXf>& m, Eigen::VectorXf* grad) {
  if (logits.size() != m.size() || logits.size() < 1) {
    throw std::invalid_argument("SoftmaxCrossEntropy: logits and target must have one size >= 1");
  }
  const float shift = logits.maxCoeff();
  const float log_sum = std::log((logits.array() - shift).exp().sum()) + shift;
  *grad = (logits.array() - log_sum).exp();  // p
  constexpr float kLogFloor = -69.0776f;     // log(1e-30)
  float loss = 0.0f;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (m[i] != 0.0f) loss -= m[i] * std::max(logits[i] - log_sum, kLogFloor);
  }
  *grad -= m;
  return loss;
}

}  // namespace swarm::core::math
