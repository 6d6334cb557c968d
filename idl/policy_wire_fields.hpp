#pragma once
/// Which member of the `swarm/policy` wire message (swarm_wire_Policy, idl/swarm.idl) carries
/// each declared field of QPolicySnapshot (core/learning/q_policy_snapshot_fields.hpp), and the
/// run's shape that each carried size must have. The wire visitors (idl/policy_wire_codec.hpp)
/// walk the declaration and look every field up here, so the declaration drives the wire as it
/// drives the checkpoint; this file only names members.
///
/// Carrier(msg, key, Tag<T>) has one overload per declared field type T and returns the member
/// carrying the field `key` (its path below the message: "support.atoms"; within a posterior,
/// "phi_y"), or null. So a declared field:
///   - of a type no overload takes does not compile;
///   - of a known type but without a member here makes the visitors throw std::logic_error
///     naming it, which tests/idl/policy_wire_fields_test.cpp catches for every declared field.
/// Constness follows the message: a const message gives const members.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/math/bayes_linreg.hpp"
#include "core/math/state_fields.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

template <typename T>
struct Tag {};

/// A lower-triangular d x d factor as the wire carries it: d (d + 1) / 2 values, row by row, so
/// entry (i, j <= i) is value i (i + 1) / 2 + j. The strict upper triangle is not carried (zero).
template <typename Seq>
struct PackedLower {
  Seq* values;
};

template <typename M>
concept PolicyWire = core::math::StateOf<M, swarm_wire_Policy>;
template <typename M>
concept PosteriorWire = core::math::StateOf<M, swarm_wire_ActionPosterior>;

// --- swarm_wire_Policy: the snapshot's fields, its support, network and prior --------------

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<std::uint32_t>) -> decltype(&m.version) {
  return key == "version" ? &m.version : nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<std::int64_t>) -> decltype(&m.transitions) {
  return key == "transitions" ? &m.transitions : nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<int>) -> decltype(&m.num_actions) {
  if (key == "num_actions") return &m.num_actions;
  if (key == "support.atoms") return &m.atoms;
  return nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<double>) -> decltype(&m.discount) {
  if (key == "support.v_min") return &m.v_min;
  if (key == "support.v_max") return &m.v_max;
  if (key == "discount") return &m.discount;
  if (key == "prior.lambda_prior") return &m.prior_lambda;
  if (key == "prior.a0") return &m.prior_a0;
  if (key == "prior.b0") return &m.prior_b0;
  return nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<std::vector<int>>) -> decltype(&m.layer_sizes) {
  return key == "network.layer_sizes" ? &m.layer_sizes : nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<std::vector<float>>) -> decltype(&m.weights) {
  return key == "network.values" ? &m.weights : nullptr;
}

template <PolicyWire M>
auto Carrier(M& m, std::string_view key, Tag<std::vector<core::math::BayesLinRegState>>)
    -> decltype(&m.posteriors) {
  return key == "posteriors" ? &m.posteriors : nullptr;
}

// --- swarm_wire_ActionPosterior: one posterior's fields --------------------------------------

template <PosteriorWire M>
auto Carrier(M& m, std::string_view key, Tag<Eigen::MatrixXd>)
    -> PackedLower<std::remove_reference_t<decltype((m.precision_cholesky))>> {
  return {key == "precision_cholesky" ? &m.precision_cholesky : nullptr};
}

template <PosteriorWire M>
auto Carrier(M& m, std::string_view key, Tag<Eigen::VectorXd>) -> decltype(&m.phi_y) {
  return key == "phi_y" ? &m.phi_y : nullptr;
}

template <PosteriorWire M>
auto Carrier(M& m, std::string_view key, Tag<double>) -> decltype(&m.yy) {
  return key == "yy" ? &m.yy : nullptr;
}

template <PosteriorWire M>
auto Carrier(M& m, std::string_view key, Tag<std::int64_t>) -> decltype(&m.count) {
  return key == "count" ? &m.count : nullptr;
}

// --- Declared fields the wire leaves out, and the carried sizes the run's shape fixes --------

/// A declared field the wire does not carry because every reader knows it from its run's shape:
/// prior.dim, the feature dimension d. nullopt for every other key.
inline std::optional<int> GivenByRunShape(std::string_view key, const RunShape& shape) {
  if (key == "prior.dim") return shape.feature_size;
  return std::nullopt;
}

/// Network parameters of layer sizes n_0..n_L: sum over l of n_l n_{l-1} + n_l (64 bits).
std::int64_t ParameterCount(const std::vector<int>& layer_sizes);

/// How a received field differs from the run's shape (a sentence), or nullopt if it fits or the
/// field has no shape. `x` is the field as received (sizes as sent; nothing multiplied in int).
std::optional<std::string> ShapeProblem(std::string_view key, int x, const RunShape& shape);
std::optional<std::string> ShapeProblem(std::string_view key, const std::vector<int>& x,
                                        const RunShape& shape);
std::optional<std::string> ShapeProblem(std::string_view key, const std::vector<float>& x,
                                        const RunShape& shape);
std::optional<std::string> ShapeProblem(std::string_view key, const Eigen::MatrixXd& x,
                                        const RunShape& shape);
std::optional<std::string> ShapeProblem(std::string_view key, const Eigen::VectorXd& x,
                                        const RunShape& shape);
/// A list's entry count (the posteriors: num_actions for a Bayesian run, else none).
std::optional<std::string> ListShapeProblem(std::string_view key, std::int64_t count,
                                            const RunShape& shape);
/// Fields without a shape (numbers other than sizes).
template <typename T>
std::optional<std::string> ShapeProblem(std::string_view, const T&, const RunShape&) {
  return std::nullopt;
}

}  // namespace swarm::wire
