#pragma once
/// LunarLander-v2, discrete actions, no wind (../shared/specs/envs.md, "LunarLander-v3 (v2
/// differences at the end)"), on Box2D 2.4.1 (Debian's libbox2d; Gymnasium uses Box2D 2.3 through
/// pybox2d). The world, terrain, lander, legs, joints, engine impulses, reward shaping and
/// termination are set up as Gymnasium does; Box2D computes in float32, the reward and the
/// observation are computed in double from Box2D's values as Gymnasium computes them in Python
/// floats, and the observation is returned as float32. Exact numbers cannot match Gymnasium's
/// (another Box2D version, another random stream); the behaviour and the reward scale do.
///
/// World: W = 20 by H = 40/3 units (600 x 400 px at SCALE 30), gravity (0, -10), one step
/// = world.Step(1/50 s, 180 velocity, 60 position iterations). A new b2World at every Reset (v3's
/// fix of v2's reused world; otherwise v2 and v3 agree for discrete actions without wind).
/// Particles are not simulated: Gymnasium makes them only when rendering, and they never touch
/// the lander.
///
/// Actions: 0 nothing, 1 left orientation engine, 2 main engine, 3 right orientation engine.
/// Observation (8): (x - W/2)/(W/2), (y - (H/4 + 18/30))/(H/2), vx (W/2)/50, vy (H/2)/50, angle
/// [rad], 20 omega/50, leg 0 contact, leg 1 contact (x, y: the lander body's origin; v: its
/// centre of mass velocity).
/// Reward: shaping = -100 |(s0, s1)| - 100 |(s2, s3)| - 100 |s4| + 10 s6 + 10 s7; reward = shaping
/// - previous shaping - 0.3 (main engine fired) - 0.03 (side engine fired); -100 and terminated
/// when the lander body touched the ground or |s0| >= 1; +100 and terminated when the lander
/// body is asleep (Box2D's sleep rule; overrides the crash). Truncated at 1000 steps. A leg's
/// contact flag is Gymnasium's: set on the begin, cleared on the end of any of its contacts.
///
/// Randomness: Reset draws from the caller's Rng the 12 terrain heights ~ U[0, H/2), the initial
/// push (two components ~ U[-1000, 1000) N, acting during the first world step) and a 53-bit
/// noise seed. The engines' dispersion of step k (two draws ~ U[-1, 1)/30, drawn every step,
/// firing or not) comes from the stream (noise_seed, k), so the state below determines every
/// later step.
///
/// The state vector holds the terrain, the three bodies' poses and velocities, the contact
/// flags, the previous shaping and the noise stream's position. SetStateVector builds a new
/// world from it. Box2D's solver also carries warm-start impulses of the joints and contacts and
/// the bodies' sleep timers, which the state does not hold, so a run continued from
/// SetStateVector(StateVector()) is close to, not bit-equal with, the run it was taken from; a
/// run from a given state is deterministic.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

class LunarLander {
 public:
  static constexpr int kObsDim = 8;
  static constexpr int kNumActions = 4;
  static constexpr int kMaxSteps = 1000;  ///< v2 time limit
  static constexpr int kTerrainChunks = 11;
  static constexpr int kStateDim = 36;
  /// terrain_i: the smoothed ground height [world units] at x = 2 i (i = 0..10; the helipad is
  /// between x = 8 and 12). Bodies: the body origin (x, y), angle [rad], centre of mass velocity
  /// (vx, vy) [units/s] and angular velocity omega [rad/s]. Contacts and game_over 0/1.
  /// noise_seed: an integer in [0, 2^53); noise_index: the next step's index in that stream.
  /// awake: 1 while the lander body is awake (0 after a landing that ends asleep).
  static constexpr std::array<std::string_view, kStateDim> kStateFields{
      "terrain_0",    "terrain_1",    "terrain_2",    "terrain_3",   "terrain_4",
      "terrain_5",    "terrain_6",    "terrain_7",    "terrain_8",   "terrain_9",
      "terrain_10",   "lander_x",     "lander_y",     "lander_angle", "lander_vx",
      "lander_vy",    "lander_omega", "leg0_x",       "leg0_y",      "leg0_angle",
      "leg0_vx",      "leg0_vy",      "leg0_omega",   "leg1_x",      "leg1_y",
      "leg1_angle",   "leg1_vx",      "leg1_vy",      "leg1_omega",  "leg0_contact",
      "leg1_contact", "game_over",    "prev_shaping", "noise_seed",  "noise_index",
      "awake"};

  /// No world until Reset or SetStateVector (Step before either throws std::logic_error).
  LunarLander();
  ~LunarLander();
  /// A copy rebuilds its own world from other.StateVector() (see the header comment).
  LunarLander(const LunarLander& other);
  LunarLander& operator=(const LunarLander& other);
  LunarLander(LunarLander&&) noexcept;
  LunarLander& operator=(LunarLander&&) noexcept;

  /// A new episode: a new world, terrain and push from rng, then one no-op step as Gymnasium's
  /// reset does (it sets the first shaping and is not counted by the time limit). Returns that
  /// step's observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One env step: the engine impulse of `action` (in [0, 4); std::invalid_argument otherwise),
  /// then one world step; reward and termination as in the header comment.
  EnvStep Step(int action);

  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// A new world from kStateFields-ordered values and the step count of the time limit (>= 0).
  /// v must have kStateDim finite entries, the flags 0 or 1, noise_seed an integer in
  /// [0, 2^53), noise_index an integer >= 0; std::invalid_argument otherwise.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  /// The observation of the current state (requires a world).
  Eigen::VectorXf Observation() const;
  /// The shaping term of the current state (the reward's potential).
  double Shaping() const;

 private:
  struct Physics;  // the Box2D world and bodies (lunar_lander.cpp)
  std::unique_ptr<Physics> physics_;
  int steps_{0};
};

}  // namespace swarm::core::envs
