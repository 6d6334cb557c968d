#pragma once
/// The persistent fields of the math state that models and learners are made of
/// (core/math/state_fields.hpp says how they are used): the C51 support, an MLP's parameters, a
/// posterior's prior and state, Adam's moments. Order = the order checkpoints store them in; a
/// change here changes the checkpoint format (learner/checkpoint.hpp, kCheckpointFormat). The
/// value checks are what every reader of a file or sample requires (core/math/state_checks.hpp);
/// sizes (atoms, layer sizes, dim) are checked against the reader's header or run shape instead.

#include "core/math/adam.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/categorical.hpp"
#include "core/math/mlp.hpp"
#include "core/math/state_fields.hpp"

namespace swarm::core::math {

template <StateOf<CategoricalSupport> S, typename V>
void VisitFields(S& s, V& v) {
  v.Field(s.atoms, StateField{"atoms"});
  v.Field(s.v_min, StateField{"v_min", ValueCheck::kFinite});
  v.Field(s.v_max, StateField{"v_max", ValueCheck::kFinite});
}

template <StateOf<MlpParams> S, typename V>
void VisitFields(S& p, V& v) {
  v.Field(p.layer_sizes, StateField{"layer_sizes"});
  v.Field(p.values, StateField{"values", ValueCheck::kFinite});
}

template <StateOf<BayesLinRegConfig> S, typename V>
void VisitFields(S& c, V& v) {
  v.Field(c.dim, StateField{"dim"});
  v.Field(c.lambda_prior, StateField{"lambda_prior", ValueCheck::kPositive});
  v.Field(c.a0, StateField{"a0", ValueCheck::kPositive});
  v.Field(c.b0, StateField{"b0", ValueCheck::kPositive});
}

template <StateOf<BayesLinRegState> S, typename V>
void VisitFields(S& s, V& v) {
  v.Field(s.precision_cholesky, StateField{"precision_cholesky", ValueCheck::kCholeskyFactor});
  v.Field(s.phi_y, StateField{"phi_y", ValueCheck::kFinite});
  v.Field(s.yy, StateField{"yy", ValueCheck::kNonNegative});
  v.Field(s.count, StateField{"count", ValueCheck::kNonNegative});
}

template <StateOf<Adam<float>::State> S, typename V>
void VisitFields(S& s, V& v) {
  v.Field(s.m, StateField{"m"});
  v.Field(s.v, StateField{"v"});
  v.Field(s.t, StateField{"t"});
}

}  // namespace swarm::core::math
