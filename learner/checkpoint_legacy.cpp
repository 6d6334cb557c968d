#include "learner/checkpoint_legacy.hpp"

namespace swarm::learner {

namespace {

template <typename T>
T Read(ByteReader& r) {
  T x{};
  r.Get(x);
  return x;
}

}  // namespace

CheckpointHeader ReadLegacyHeader(ByteReader& r, std::uint32_t format) {
  CheckpointHeader h;
  r.Get(h.policy);
  r.Get(h.sharing);
  r.Get(h.models);
  r.Get(h.observation_bodies);
  r.Get(h.sensing_range_m);
  r.Get(h.observation_horizon_s);
  r.Get(h.obs_dim);
  r.Get(h.speed_deltas_mps);
  r.Get(h.heading_deltas_rad);
  r.Get(h.episodes);
  r.Get(h.seed);
  r.Get(h.scenario);
  if (format >= 2) {
    const auto gate = Read<std::uint8_t>(r);
    if (gate > 1 || (format == 2 && gate != 1)) r.Fail("corrupt header (threat gate)");
    h.threat_gate.enabled = gate == 1;
  }
  if (h.threat_gate.enabled) {
    r.Get(h.threat_gate.horizon_s);
    r.Get(h.threat_gate.margin_m);
    r.Get(h.threat_gate.hold_s);
    h.threat_gate.moving_only = Read<std::uint8_t>(r) != 0;
  }
  if (format >= 3) {
    if (Read<std::uint8_t>(r) != 1) r.Fail("corrupt header (safety shield)");
    h.safety_shield.enabled = true;
    r.Get(h.safety_shield.horizon_s);
    r.Get(h.safety_shield.margin_m);
  }
  return h;
}

}  // namespace swarm::learner
