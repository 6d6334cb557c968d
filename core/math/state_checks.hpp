#pragma once
/// The value checks of the persistent-state declarations (ValueCheck, core/math/state_fields.hpp),
/// written once for every reader: the checkpoint reader refuses a file whose declared field fails
/// its check, the wire reader drops the sample and counts it by what it violated.

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/math/state_fields.hpp"

namespace swarm::core::math {

/// What a value violates of its field's check. The wire reader counts kOutOfRange as "range",
/// kNonFinite as "non_finite", kNotPositiveDefinite as "not_positive_definite" and kNotPositive
/// as "prior" (a prior's parameters are the only fields declared kPositive).
enum class Violation : std::uint8_t {
  kNone,
  kOutOfRange,           ///< kNonNegative or kUnitInterval: a finite value outside the range
  kNonFinite,            ///< a NaN or infinity where finite values are required
  kNotPositiveDefinite,  ///< kCholeskyFactor: not square, or a diagonal entry not > 0
  kNotPositive,          ///< kPositive: not finite and > 0
};

/// The requirement of a check, for messages ("must be finite and > 0").
inline const char* Requirement(ValueCheck check) {
  switch (check) {
    case ValueCheck::kNone:
      return "may be anything";
    case ValueCheck::kFinite:
      return "must be finite";
    case ValueCheck::kNonNegative:
      return "must be finite and >= 0";
    case ValueCheck::kUnitInterval:
      return "must be in [0, 1]";
    case ValueCheck::kPositive:
      return "must be finite and > 0";
    case ValueCheck::kCholeskyFactor:
      return "must be a Cholesky factor (square, finite, diagonal > 0)";
  }
  return "";
}

/// One number against a check (a kCholeskyFactor entry: finite; the diagonal is the matrix's).
template <typename T>
  requires std::is_arithmetic_v<T>
Violation CheckValue(T x, ValueCheck check) {
  if constexpr (std::is_same_v<T, bool>) {
    return Violation::kNone;
  } else {
    if constexpr (std::is_floating_point_v<T>) {
      if (check != ValueCheck::kNone && !std::isfinite(x)) {
        return check == ValueCheck::kPositive ? Violation::kNotPositive : Violation::kNonFinite;
      }
    }
    switch (check) {
      case ValueCheck::kNone:
      case ValueCheck::kFinite:
      case ValueCheck::kCholeskyFactor:
        return Violation::kNone;
      case ValueCheck::kNonNegative:
        return x >= T{0} ? Violation::kNone : Violation::kOutOfRange;
      case ValueCheck::kUnitInterval:
        return x >= T{0} && x <= T{1} ? Violation::kNone : Violation::kOutOfRange;
      case ValueCheck::kPositive:
        return x > T{0} ? Violation::kNone : Violation::kNotPositive;
    }
    return Violation::kNone;
  }
}

/// Every element of a vector of numbers; the first violation.
template <typename T>
  requires std::is_arithmetic_v<T>
Violation CheckValue(const std::vector<T>& v, ValueCheck check) {
  for (const T& x : v) {
    if (const Violation found = CheckValue(x, check); found != Violation::kNone) return found;
  }
  return Violation::kNone;
}

/// Every entry of a dense matrix or vector; for kCholeskyFactor also squareness and a diagonal
/// > 0 (non-finite entries first: an infinite diagonal is kNonFinite).
template <typename M>
  requires std::derived_from<M, Eigen::PlainObjectBase<M>>
Violation CheckValue(const M& m, ValueCheck check) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (const Violation found = CheckValue(m.data()[i], check); found != Violation::kNone) {
      return found;
    }
  }
  if (check == ValueCheck::kCholeskyFactor &&
      (m.rows() != m.cols() || !(m.diagonal().array() > 0).all())) {
    return Violation::kNotPositiveDefinite;
  }
  return Violation::kNone;
}

/// Texts carry no checked values.
inline Violation CheckValue(const std::string&, ValueCheck) { return Violation::kNone; }
inline Violation CheckValue(const std::vector<std::string>&, ValueCheck) {
  return Violation::kNone;
}

}  // namespace swarm::core::math
