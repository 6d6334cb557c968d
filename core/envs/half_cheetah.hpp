#pragma once
/// HalfCheetah-v4 as Gymnasium defines it (../shared/specs/envs.md, "HalfCheetah-v4"), simulated
/// by Debian's MuJoCo 2.2.2 on the model of half_cheetah_model.hpp (timestep 0.01 s, 5 MuJoCo
/// steps per env step, so dt = 0.05 s).
///
/// - Action: 6 motor commands in [-1, 1] (order bthigh, bshin, bfoot, fthigh, fshin, ffoot); the
///   torque is gear x command, MuJoCo clamps the command to [-1, 1].
/// - Observation (17, float32 here; Gymnasium's is float64): qpos[1:] (rootz, rooty, the six
///   joint angles) then qvel (9); the root's x position is left out.
/// - Reward: 1.0 x_velocity - 0.1 |a|^2, x_velocity = (x_after - x_before) / dt of the rootx
///   coordinate, |a|^2 of the action as passed in (not clamped).
/// - Never terminates; truncated on the 1000th step.
/// - Reset: MuJoCo's reset, then qpos = qpos0 + U[-0.1, 0.1) per entry (9 draws), then
///   qvel = 0.1 N(0, 1) per entry (9 draws), from the project's seeded Rng (not numpy's).
///
/// The full state is qpos (9), qvel (9) and MuJoCo's qacc_warmstart (9, the constraint solver's
/// starting point, carried from one MuJoCo step to the next; mj_forward, as in a reset, sets it
/// to the current acceleration): with all three restored a step is replayed bit for bit. Copies are deep (each copy simulates on its own; the compiled model,
/// which never changes, is shared).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

struct mjModel_;
struct mjData_;

namespace swarm::core::envs {

class HalfCheetah {
 public:
  static constexpr int kObsDim = 17;
  static constexpr int kActionDim = 6;
  static constexpr double kActionLow = -1.0;
  static constexpr double kActionHigh = 1.0;
  static constexpr int kMaxSteps = 1000;  ///< v4 time limit
  static constexpr int kFrameSkip = 5;    ///< MuJoCo steps per env step
  static constexpr int kNq = 9;           ///< generalised coordinates (= velocities)
  static constexpr double kForwardRewardWeight = 1.0;
  static constexpr double kCtrlCostWeight = 0.1;
  static constexpr double kResetNoiseScale = 0.1;
  static constexpr int kStateDim = 3 * kNq;
  static constexpr std::array<std::string_view, kStateDim> kStateFields{
      "rootx",           "rootz",           "rooty",           "bthigh",
      "bshin",           "bfoot",           "fthigh",          "fshin",
      "ffoot",           "rootx_dot",       "rootz_dot",       "rooty_dot",
      "bthigh_dot",      "bshin_dot",       "bfoot_dot",       "fthigh_dot",
      "fshin_dot",       "ffoot_dot",       "rootx_warmstart", "rootz_warmstart",
      "rooty_warmstart", "bthigh_warmstart", "bshin_warmstart", "bfoot_warmstart",
      "fthigh_warmstart", "fshin_warmstart", "ffoot_warmstart"};

  /// Compiles the model; the state is MuJoCo's reset state (qpos0 = 0, at rest). Throws
  /// std::runtime_error with MuJoCo's message if the model does not compile.
  HalfCheetah();
  HalfCheetah(const HalfCheetah& other);
  HalfCheetah& operator=(const HalfCheetah& other);
  HalfCheetah(HalfCheetah&& other) noexcept;
  HalfCheetah& operator=(HalfCheetah&& other) noexcept;
  ~HalfCheetah();

  /// A new episode (see the header comment). Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One env step with action (kActionDim x 1, finite; std::invalid_argument otherwise).
  EnvStep Step(const Eigen::Ref<const Eigen::VectorXd>& action);

  /// The full state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// Sets the full state (kStateDim finite values; std::invalid_argument otherwise) and the step
  /// count of the time limit (>= 0), then recomputes MuJoCo's derived quantities.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  /// Seconds of simulated time per env step (0.05).
  double Dt() const;
  Eigen::VectorXf Observation() const;

 private:
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  std::shared_ptr<const mjModel_> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
  int steps_{0};
};

}  // namespace swarm::core::envs
