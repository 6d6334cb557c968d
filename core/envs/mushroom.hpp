#pragma once
/// The Mushroom contextual bandit (paper §VII-A; Riquelme et al. 2018): UCI "agaricus-lepiota"
/// records become one-hot contexts, and an agent decides for a random mushroom per step whether to
/// eat it.
///
/// Parsing works on text already in memory (core/ does no file I/O; the caller reads the file).

#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// The UCI file as contexts and labels.
struct MushroomData {
  /// One row per record (rows x dims), entries 0 or 1. Column blocks follow the 22 attributes in
  /// file order; inside a block, one column per distinct value that occurs in that column of the
  /// data ('?' counts as a value), in ascending character order — the encoding of pandas'
  /// get_dummies. For the full UCI file this is 8124 x 117.
  Eigen::MatrixXf contexts;
  /// edible[i] is true iff record i has class 'e' (false for 'p').
  std::vector<bool> edible;

  int Rows() const { return static_cast<int>(contexts.rows()); }
  int Dims() const { return static_cast<int>(contexts.cols()); }
};

/// Number of attributes per record after the class letter (the UCI format).
inline constexpr int kMushroomAttributes = 22;

/// Parses UCI agaricus-lepiota text: one record per line, the class letter ('e' or 'p') and 22
/// attribute letters, comma separated, each field exactly one printable character. Blank lines are
/// ignored; "\r\n" line ends are accepted. Throws std::invalid_argument naming the line number
/// (1-based) and the reason for empty input, a wrong field count (e.g. a truncated file), an
/// unknown class or a field that is not one printable character.
MushroomData ParseMushroom(std::string_view text);

/// Expected rewards and reward noise of the bandit (paper §VII-A).
struct MushroomRewards {
  double eat_edible_mean{1.0};      ///< mean reward for eating a safe mushroom
  double eat_poisonous_mean{-3.0};  ///< mean reward for eating a poisonous mushroom
  double eat_stddev{1.0};           ///< standard deviation of both eating rewards
  double no_eat_reward{0.0};        ///< deterministic reward for not eating
};

/// Actions of the bandit.
inline constexpr int kNoEat = 0;
inline constexpr int kEat = 1;
inline constexpr int kMushroomActions = 2;

/// The bandit environment: holds a reference to the data (which must outlive it) and the reward
/// model; all randomness comes from the caller's engine.
class MushroomBandit {
 public:
  /// Throws std::invalid_argument if `data` has no rows or the reward standard deviation is
  /// negative or non-finite.
  MushroomBandit(const MushroomData& data, const MushroomRewards& rewards = {});

  /// Index of a uniformly drawn record, in [0, Rows()).
  int SampleContext(math::Rng& rng) const;
  /// Context row `index` (1 x Dims()).
  Eigen::Ref<const Eigen::RowVectorXf> Context(int index) const {
    return data_->contexts.row(index);
  }
  /// Expected reward of `action` (kNoEat or kEat) for record `index`.
  double ExpectedReward(int index, int action) const;
  /// A reward draw for `action` on record `index`.
  double SampleReward(int index, int action, math::Rng& rng) const;
  /// The oracle's action: eat iff the mushroom is edible.
  int OracleAction(int index) const { return data_->edible[index] ? kEat : kNoEat; }
  /// Pseudo-regret of `action`: expected oracle reward minus expected reward of `action` (>= 0).
  double PseudoRegret(int index, int action) const {
    return ExpectedReward(index, OracleAction(index)) - ExpectedReward(index, action);
  }

  int Rows() const { return data_->Rows(); }
  int Dims() const { return data_->Dims(); }
  bool Edible(int index) const { return data_->edible[index]; }

 private:
  const MushroomData* data_;
  MushroomRewards rewards_;
};

}  // namespace swarm::core::envs
