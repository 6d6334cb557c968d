#pragma once
/// Keeps a DDS run off the host's network (issue 8; DDS.md "Isolation"). Cyclone binds its
/// receive sockets to 0.0.0.0 whatever interface its config names, so a config cannot make a run
/// loopback-only. A private network namespace can: the orchestrator moves itself into a new one
/// whose only interface is `lo` before it creates any DDS entity or child, and every process it
/// starts inherits it. No socket of the run then exists in the host's namespace, and no packet
/// from outside the host (or from another run) can reach it.
///
/// Needs CAP_SYS_ADMIN (root) for unshare(CLONE_NEWNET). runtime.network_isolation decides what
/// happens without it: auto falls back to the host's namespace with a warning that also goes to
/// metrics.json; required fails the run; off never tries (runs that must reach other hosts).

#include <string>

#include "core/config/run_config.hpp"

namespace swarm::orchestrator {

struct IsolationOutcome {
  bool isolated{false};  ///< this process now lives in a private loopback-only namespace
  std::string detail;    ///< "private network namespace", or why not
};

/// Applies `mode` to the calling process. Call before any thread or child exists (a namespace
/// change affects the calling thread and what it creates afterwards). Throws std::runtime_error
/// when `mode` is kRequired and the namespace cannot be made.
IsolationOutcome IsolateNetwork(core::config::NetworkIsolation mode);

}  // namespace swarm::orchestrator
