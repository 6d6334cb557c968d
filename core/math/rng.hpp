#pragma once
/// Seeded randomness for the whole project (STYLE.md principle 7).
///
/// Every random draw in bnl-swarm comes from an `Rng` that the caller passes in explicitly; there
/// is no global engine. Independent streams (per seed, per robot, per episode, per network) are
/// derived from one master seed with `DeriveSeed`, so a run is reproducible from that seed alone
/// and streams do not overlap in practice.

#include <cstdint>
#include <initializer_list>
#include <random>

namespace swarm::core::math {

/// The project's random engine: 64-bit Mersenne Twister (its output sequence is fixed by the C++
/// standard, so results do not depend on the standard library).
using Rng = std::mt19937_64;

/// One step of SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Seed of the child stream `path` of `master`, e.g. DeriveSeed(seed, {kRobotStream, robot_id,
/// episode}). Different paths give statistically independent seeds; the same path always gives the
/// same seed.
constexpr std::uint64_t DeriveSeed(std::uint64_t master, std::initializer_list<std::uint64_t> path) {
  std::uint64_t h = SplitMix64(master);
  for (std::uint64_t p : path) h = SplitMix64(h ^ SplitMix64(p + 0x632BE59BD9B4E019ULL));
  return h;
}

/// An engine seeded from a derived seed.
inline Rng MakeRng(std::uint64_t master, std::initializer_list<std::uint64_t> path) {
  return Rng(DeriveSeed(master, path));
}

}  // namespace swarm::core::math
