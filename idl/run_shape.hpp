#pragma once
/// The shape of one run, as every sample on its wire must have it (issue 21, the validating
/// edge): built once per node from its config by MakeRunShape, the one function every node
/// calls, and checked by every FromWire (idl/learning_convert.hpp, idl/formation_convert.hpp).
///
/// A sample that does not fit is not converted: FromWire returns a Rejection naming the first
/// check it failed and its DropReason (idl/files/sample_drops.hpp), and the node drops and counts
/// it (SampleDrops). Nothing below the edge sees it, so nothing below the edge throws on it.
/// The checks run in this order: shape (sizes), range (ids, actions, episodes), finiteness,
/// positive definiteness, prior. Sizes are compared in 64 bits, so wire values near 2^31 cannot
/// overflow (`num_actions * atoms`, `d (d + 1) / 2`).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/run_config.hpp"
#include "idl/files/sample_drops.hpp"

namespace swarm::wire {

struct RunShape {
  int robots{0};            ///< formation robots: robot ids are 0..robots-1
  int bodies{0};            ///< robots + obstacles in a world_state sample
  int episodes{0};          ///< episode numbers are 0..episodes-1
  int observation_size{0};  ///< values per observation (core/formation/observation.hpp)
  int num_actions{0};       ///< discrete actions (core/formation/action_set.hpp)
  int atoms{0};             ///< C51 support size of a learned model
  int feature_size{0};      ///< d: the last hidden layer, the posteriors' dimension
  int models{0};            ///< model ids are 0..models-1 (learned policies; else 0)
  bool bayesian{false};     ///< a model carries num_actions posteriors (else none: DQN)
  /// The learned model's network: observation_size, hidden sizes..., num_actions * atoms
  /// (empty for a run without a learned policy).
  std::vector<int> layer_sizes;
};

/// The run's shape from its config (after every CLI override, as the node runs it).
RunShape MakeRunShape(const core::config::RunConfig& config);

/// Why FromWire refused a sample: the reason it is counted under and a sentence for the log.
struct Rejection {
  runfiles::DropReason reason{runfiles::DropReason::kShape};
  std::string detail;
};

/// A converted sample, or why it was refused.
template <typename T>
class Checked {
 public:
  Checked(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Checked(Rejection rejection)                    // NOLINT(google-explicit-constructor)
      : rejection_(std::move(rejection)) {}
  bool ok() const { return value_.has_value(); }
  /// Requires ok().
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  /// Requires !ok().
  const Rejection& rejection() const { return rejection_; }

 private:
  std::optional<T> value_;
  Rejection rejection_;
};

/// One reader's dropped samples, by reason. The first drop of each reason is logged as a
/// warning with its detail (`<who>: dropped a <topic> sample (<reason>): <detail>`); later ones
/// of that reason are only counted, so a flood does not flood the log.
class SampleDrops {
 public:
  /// who: the node ("learner", "agent 3"); topic: what it reads ("experience").
  SampleDrops(std::string who, std::string topic)
      : who_(std::move(who)), topic_(std::move(topic)) {}
  void Drop(const Rejection& rejection);
  /// A sample from a writer that does not hold the role (kForeign).
  void DropForeign(std::string_view writer_role);
  const runfiles::DropCounts& Counts() const { return counts_; }

 private:
  std::string who_;
  std::string topic_;
  runfiles::DropCounts counts_;
};

}  // namespace swarm::wire
