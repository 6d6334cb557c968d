#pragma once
/// Why a received sample was dropped (issue 21, the validating edge), in one table that every
/// node, the wire converters and metrics.json share. A node drops a sample for exactly one
/// reason, the first check it fails (idl/run_shape.hpp for the order), and counts it here.
///
/// In metrics.json (`learner.dropped_by_reason`, `dds.dropped_by_reason`) the counts are an
/// object keyed by DropReasonName; their sum is the `dropped_samples` beside it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

namespace swarm::runfiles {

enum class DropReason : std::uint8_t {
  kShape,      ///< a size differs from the run's (observation, network, posterior, bodies)
  kRange,      ///< an id, action, episode, tick or count outside the run's range
  kNonFinite,  ///< a NaN or infinite value
  kNotPositiveDefinite,  ///< a Cholesky factor with a zero, negative or non-finite diagonal
  kPrior,                ///< a posterior prior parameter (lambda, a0, b0) that is not > 0
  kForeign,              ///< from a writer that does not hold the role (idl/provenance.hpp)
};
inline constexpr std::size_t kDropReasonCount = 6;

/// "shape", "range", "non_finite", "not_positive_definite", "prior", "foreign".
std::string_view DropReasonName(DropReason reason);

/// Samples dropped, per reason (indexed by the enum's value).
struct DropCounts {
  std::array<std::uint64_t, kDropReasonCount> by_reason{};

  std::uint64_t& operator[](DropReason r) { return by_reason[static_cast<std::size_t>(r)]; }
  std::uint64_t operator[](DropReason r) const { return by_reason[static_cast<std::size_t>(r)]; }
  std::uint64_t Total() const;
  DropCounts& operator+=(const DropCounts& other);
  /// Element-wise difference; requires every count of `earlier` <= this one's (a delta since).
  DropCounts Since(const DropCounts& earlier) const;
  bool operator==(const DropCounts&) const = default;
};

/// {"shape": n, "range": n, ...}: every reason, zeros included.
nlohmann::json DropCountsToJson(const DropCounts& counts);
/// Inverse of DropCountsToJson; reasons missing from `j` (an older file) count 0. Throws
/// nlohmann::json::exception on a mistyped value.
DropCounts DropCountsFromJson(const nlohmann::json& j);

}  // namespace swarm::runfiles
