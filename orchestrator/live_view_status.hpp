#pragma once
/// The JSON the live page polls (GET /live.json?from=K, orchestrator/live_view.hpp):
///   {"running": bool,
///    "frame": null | {"episode", "tick", "end" ("none"|"success"|"collision"|"timeout"),
///                     "policy_version", "kinds": [0 robot | 1 obstacle per body],
///                     "bodies": [x, y, heading per body]},   // metres, radians, world frame
///    "finished": {"episodes", "success", "collision", "timeout"},  // counts over finished
///    "policy_version": the last finished episode's (0 before any),
///    "curve_from": K,
///    "curve": [[episode, mean_return, end] for finished episodes K, K+1, ...]}
/// The page keeps the curve rows it has and asks only for the rest (from = rows it has). Numbers
/// are written in the shortest form that reads back as the same double, so the page draws the
/// world_state's very values.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/formation/metrics.hpp"
#include "orchestrator/live_view_feed.hpp"

namespace swarm::orchestrator {

/// The status document above. `curve_from` past the end gives an empty curve.
std::string LiveStatusJson(const std::optional<LiveFrame>& frame,
                           const std::vector<core::formation::EpisodeResult>& finished,
                           std::size_t curve_from, bool running);

}  // namespace swarm::orchestrator
