#pragma once
/// The headers of checkpoint formats 1-3, which were written field by field before the header
/// was declared (checkpoint_header.hpp). Only the header differs from format 4: the models, the
/// learner states and the progress are stored exactly as format 4 stores them
/// (checkpoint_codec.hpp), so they are read by the same declarations.
///
/// Formats 1-3: policy, sharing (strings), models, observation_bodies (i32), sensing_range_m,
/// observation_horizon_s (f64), obs_dim (i32), speed_deltas_mps, heading_deltas_rad (f64
/// vectors), episodes (i64), seed (u64), scenario (string); then
///   format 1: nothing (trained without the threat gate and the safety shield);
///   format 2: u8 1, the threat gate (horizon_s, margin_m, hold_s f64, moving_only u8);
///   format 3: u8 gate flag, the gate if the flag is 1, u8 1, the safety shield (horizon_s,
///             margin_m f64).

#include <cstdint>

#include "learner/checkpoint_codec.hpp"
#include "learner/checkpoint_header.hpp"

namespace swarm::learner {

/// Reads a format-1, -2 or -3 header. Its `training` is nullopt (those formats do not record
/// it). Throws CheckpointError (via r.Fail) for a corrupt header.
CheckpointHeader ReadLegacyHeader(ByteReader& r, std::uint32_t format);

}  // namespace swarm::learner
