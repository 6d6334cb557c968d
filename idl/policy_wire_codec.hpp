#pragma once
/// The `swarm/policy` wire format as two visitors over the QPolicySnapshot declaration
/// (core/learning/q_policy_snapshot_fields.hpp), as the checkpoint's are (learner/
/// checkpoint_codec.hpp): WireWriter points a swarm_wire_Policy at a snapshot's values, WireReader
/// builds a snapshot from one. Each declared field goes to the member idl/policy_wire_fields.hpp
/// names for it; numbers are copied bit for bit, so a model that crosses DDS acts exactly like
/// the learner's own copy.
///
/// The reader checks every field as it reads it: its size against the run's shape
/// (idl/policy_wire_fields.hpp), then its declared value check (core/math/state_checks.hpp, the
/// checkpoint reader's too). A sample is refused for the first problem in the edge's order
/// (idl/run_shape.hpp: shape, range, non-finite, positive definiteness, prior), whatever field
/// order found them in.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/math/state_checks.hpp"
#include "idl/policy_wire_fields.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// What a filled wire Policy points at besides the snapshot's own vectors: the packed factors
/// and the posterior entries. Valid until the next fill.
struct PolicyWireBuffers {
  std::vector<std::vector<double>> packed_factors;
  std::vector<swarm_wire_ActionPosterior> posteriors;
};

/// The member `key` is carried by; throws std::logic_error when the wire carries no such field
/// (a declaration ahead of idl/policy_wire_fields.hpp: a bug, on every sample alike).
template <typename W>
W& CarriedBy(W* member, const std::string& key) {
  if (member == nullptr) {
    throw std::logic_error("QPolicySnapshot field '" + key +
                           "' has no swarm_wire_Policy member: name it in "
                           "idl/policy_wire_fields.hpp (and idl/swarm.idl)");
  }
  return *member;
}
template <typename Seq>
PackedLower<Seq> CarriedBy(PackedLower<Seq> member, const std::string& key) {
  CarriedBy(member.values, key);
  return member;
}

/// Points the members of a wire message (swarm_wire_Policy, or one posterior entry) at the
/// fields of the snapshot visited, which must outlive the message and stay unchanged.
template <typename Msg>
class WireWriter {
 public:
  WireWriter(Msg& msg, PolicyWireBuffers& buffers, std::string scope = {})
      : msg_(msg), buffers_(buffers), scope_(std::move(scope)) {}

  template <typename T, typename F>
  void Field(T& x, const F& f) {
    const std::string key = scope_ + f.key;
    if constexpr (std::is_same_v<T, int>) {
      if (GivenByRunShape(key, RunShape{})) return;
    }
    Put(x, CarriedBy(Carrier(msg_, key, Tag<T>{}), key));
  }
  template <typename S, typename F>
  void Struct(S& s, const F& f) {
    WireWriter nested(msg_, buffers_, scope_ + f.key + ".");
    VisitFields(s, nested);
  }
  template <typename S, typename F>
  void StructList(std::vector<S>& list, const F& f) {
    const std::string key = scope_ + f.key;
    auto& seq = CarriedBy(Carrier(msg_, key, Tag<std::vector<S>>{}), key);
    buffers_.posteriors.assign(list.size(), {});
    buffers_.packed_factors.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      WireWriter<swarm_wire_ActionPosterior> entry(buffers_.posteriors[i], buffers_);
      VisitFields(list[i], entry);
    }
    seq = View<std::remove_reference_t<decltype(seq)>>(buffers_.posteriors.data(), list.size());
  }

 private:
  // A sequence over `n` values at `data` that Cyclone never frees (_release = false).
  template <typename Seq, typename T>
  static Seq View(T* data, std::size_t n) {
    return {static_cast<uint32_t>(n), static_cast<uint32_t>(n), data, false};
  }

  template <typename T>
    requires std::is_arithmetic_v<T>
  void Put(const T& x, T& w) {
    w = x;
  }
  void Put(std::vector<int>& x, dds_sequence_long& w) {
    w = View<dds_sequence_long>(x.data(), x.size());
  }
  void Put(std::vector<float>& x, dds_sequence_float& w) {
    w = View<dds_sequence_float>(x.data(), x.size());
  }
  void Put(Eigen::VectorXd& x, dds_sequence_double& w) {
    w = View<dds_sequence_double>(x.data(), static_cast<std::size_t>(x.size()));
  }
  void Put(const Eigen::MatrixXd& x, PackedLower<dds_sequence_double> w) {
    std::vector<double>& packed = buffers_.packed_factors.emplace_back();
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) packed.push_back(x(i, j));
    }
    *w.values = View<dds_sequence_double>(packed.data(), packed.size());
  }

  Msg& msg_;
  PolicyWireBuffers& buffers_;
  std::string scope_;  // the key prefix of the struct being visited ("support.")
};

/// The first problem of each reason a sample has.
class WireProblems {
 public:
  void Add(runfiles::DropReason reason, std::string detail) {
    std::optional<Rejection>& first = first_[static_cast<std::size_t>(reason)];
    if (!first) first = Rejection{reason, std::move(detail)};
  }
  /// A failed value check, counted as core/math/state_checks.hpp's Violation says.
  void Add(core::math::Violation violation, std::string detail) {
    using core::math::Violation;
    using runfiles::DropReason;
    switch (violation) {
      case Violation::kNone:
        return;
      case Violation::kOutOfRange:
        return Add(DropReason::kRange, std::move(detail));
      case Violation::kNonFinite:
        return Add(DropReason::kNonFinite, std::move(detail));
      case Violation::kNotPositiveDefinite:
        return Add(DropReason::kNotPositiveDefinite, std::move(detail));
      case Violation::kNotPositive:
        return Add(DropReason::kPrior, std::move(detail));
    }
  }
  /// The problem counted: the first reason in the edge's order (DropReason's).
  std::optional<Rejection> First() const {
    for (const std::optional<Rejection>& r : first_) {
      if (r) return r;
    }
    return std::nullopt;
  }

 private:
  std::array<std::optional<Rejection>, runfiles::kDropReasonCount> first_;
};

/// Reads a snapshot's fields from a wire message (const swarm_wire_Policy, or one posterior
/// entry), recording what does not fit the run in `problems`; the snapshot is usable only if
/// none was found.
template <typename Msg>
class WireReader {
 public:
  /// scope: the key prefix in the message visited ("support."); where: the field's name in
  /// messages ("posteriors[3].").
  WireReader(Msg& msg, const RunShape& shape, WireProblems& problems, std::string scope = {},
             std::string where = {})
      : msg_(msg), shape_(shape), problems_(problems), scope_(std::move(scope)),
        where_(std::move(where)) {}

  template <typename T, typename F>
  void Field(T& x, const F& f) {
    const std::string key = scope_ + f.key;
    const std::string name = where_ + f.key;
    if constexpr (std::is_same_v<T, int>) {
      if (const std::optional<int> given = GivenByRunShape(key, shape_)) {
        x = *given;
        return;
      }
    }
    if (!Get(CarriedBy(Carrier(msg_, key, Tag<T>{}), key), x)) {
      problems_.Add(runfiles::DropReason::kShape, name + ": not a packed triangular factor");
    } else if (const std::optional<std::string> problem = ShapeProblem(key, x, shape_)) {
      problems_.Add(runfiles::DropReason::kShape, name + ": " + *problem);
    } else if (const core::math::Violation v = core::math::CheckValue(x, f.check);
               v != core::math::Violation::kNone) {
      problems_.Add(v, name + " " + core::math::Requirement(f.check));
    }
  }
  template <typename S, typename F>
  void Struct(S& s, const F& f) {
    WireReader nested(msg_, shape_, problems_, scope_ + f.key + ".", where_ + f.key + ".");
    VisitFields(s, nested);
  }
  template <typename S, typename F>
  void StructList(std::vector<S>& list, const F& f) {
    const std::string key = scope_ + f.key;
    const std::string name = where_ + f.key;
    const auto& seq = CarriedBy(Carrier(msg_, key, Tag<std::vector<S>>{}), key);
    if (const std::optional<std::string> problem = ListShapeProblem(key, seq._length, shape_)) {
      problems_.Add(runfiles::DropReason::kShape, name + ": " + *problem);
      return;
    }
    using Entry = const std::remove_pointer_t<decltype(seq._buffer)>;
    list.assign(seq._length, S{});
    for (std::size_t i = 0; i < list.size(); ++i) {
      WireReader<Entry> entry(seq._buffer[i], shape_, problems_, "",
                              name + "[" + std::to_string(i) + "].");
      VisitFields(list[i], entry);
    }
  }

 private:
  template <typename T>
    requires std::is_arithmetic_v<T>
  static bool Get(const T& w, T& x) {
    x = w;
    return true;
  }
  static bool Get(const dds_sequence_long& w, std::vector<int>& x) {
    x.assign(w._buffer, w._buffer + w._length);
    return true;
  }
  static bool Get(const dds_sequence_float& w, std::vector<float>& x) {
    x.assign(w._buffer, w._buffer + w._length);
    return true;
  }
  static bool Get(const dds_sequence_double& w, Eigen::VectorXd& x) {
    x = Eigen::Map<const Eigen::VectorXd>(w._buffer, w._length);
    return true;
  }
  // False when the count is not d (d + 1) / 2 for any d.
  static bool Get(PackedLower<const dds_sequence_double> w, Eigen::MatrixXd& x);

  Msg& msg_;
  const RunShape& shape_;
  WireProblems& problems_;
  std::string scope_;
  std::string where_;
};

template <typename Msg>
bool WireReader<Msg>::Get(PackedLower<const dds_sequence_double> w, Eigen::MatrixXd& x) {
  const std::int64_t n = w.values->_length;
  std::int64_t d = 0;
  while (d * (d + 1) / 2 < n) ++d;
  if (d * (d + 1) / 2 != n) return false;
  x = Eigen::MatrixXd::Zero(d, d);
  std::int64_t k = 0;
  for (std::int64_t i = 0; i < d; ++i) {
    for (std::int64_t j = 0; j <= i; ++j) x(i, j) = w.values->_buffer[k++];
  }
  return true;
}

}  // namespace swarm::wire
