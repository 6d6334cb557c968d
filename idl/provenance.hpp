#pragma once
/// Provenance without DDS Security (issue 8): who may say what in a run. Every sample carries the
/// run id, and anyone who learns it could write one; so each role's samples are accepted only
/// from the writer that holds the role.
///
/// Identities: every process that holds a role writes the GUID of its writer for that role into
/// the run's identity folder (`<run>/logs/identities/<role>.guid`, written atomically) before it
/// writes any sample. Every topic has its roles:
/// - `run_control`: the orchestrator;
/// - `world_state`: the world's writer of the whole snapshot; `world_state_<i>`: its writer of
///   the shard of the agent process whose first robot is i (WorldShardRole,
///   core/formation/world_shard.hpp);
/// - `command_<i>`: the command writer of the agent process whose first robot is i
///   (ProcessRole; one swarm/command sample per process and tick carries its robots' commands,
///   and it may name only that process's robots: TrustedCommandWriters);
/// - `agent_state_<i>`, `experience_<i>`: robot i's writers, in robot i's agent process
///   (RobotRole);
/// - `policy`: the run's learner (kPolicyRole; also when it serves a checkpoint).
/// A reader accepts a sample only when the GUID of the writer behind it (from the
/// discovery data Cyclone holds for its matched writers) is the one in the role's file. A
/// restarted process writes its new GUID first, so it is accepted at once, and its dead
/// predecessor is refused from then on. This holds with and without --secure: DDS Security
/// decides who may join the domain, the identity files who may speak for a role in it.
///
/// Order at a reader: a sample of another run is ignored; one that does not fit the run is
/// dropped as malformed (FromWire, idl/run_shape.hpp); one that fits, from a writer that does not
/// hold the role, is dropped as foreign. So an outsider's well-formed model with version
/// 4294967295 is refused, and never outranks the learner's versions.
///
/// This stops a stranger on the same DDS domain who knows the run id (the test: one who ends,
/// stops, steers and crashes nothing). It trusts the run folder, and it authenticates nobody on
/// the wire: that is what the DDS Security mode is for.

#include <dds/dds.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/run_config.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// A GUID as 32 lower-case hex digits.
std::string GuidText(const dds_guid_t& guid);
/// The GUID of a local entity (e.g. one's own writer).
std::string EntityGuid(dds_entity_t entity);
/// The GUID of the matched remote writer behind `publication` as `reader` sees it; "" if unknown.
std::string PublicationGuid(dds_entity_t reader, dds_instance_handle_t publication);

/// `<identities>/<role>.guid`.
std::filesystem::path IdentityFile(const std::filesystem::path& identities,
                                   const std::string& role);
/// Declares that `writer` holds the role whose file is `file` (atomic write; creates the folder).
/// Throws runfiles::WriteError (idl/files/file_write.hpp) if it cannot be written.
void DeclareIdentity(const std::filesystem::path& file, dds_entity_t writer);

/// Accepts samples of one role: from the writer named in its identity file only.
class TrustedWriter {
 public:
  explicit TrustedWriter(std::filesystem::path identity_file)
      : file_(std::move(identity_file)) {}
  /// Whether the sample `reader` received from `writer` is the role holder's (counted if not).
  bool Accept(dds_entity_t reader, dds_instance_handle_t writer);
  /// True once after the role moved to another writer (a restarted process), then false.
  bool TakeReplaced();
  std::uint64_t Refused() const { return refused_; }

 private:
  std::filesystem::path file_;
  std::optional<dds_instance_handle_t> trusted_;
  std::set<dds_instance_handle_t> refused_writers_;  ///< checked against the file as it was
  std::filesystem::file_time_type checked_at_{};
  bool replaced_{false};
  std::uint64_t refused_{0};
};

/// The role of robot `robot_id`'s writer of `topic` ("command", "agent_state", "experience"):
/// "<topic>_<robot_id>".
std::string RobotRole(std::string_view topic, int robot_id);
/// The role of the writer of `topic` of the agent process whose first robot is `first_robot`
/// (swarm/command: one writer per process): "<topic>_<first_robot>", for a process of one robot
/// its robot's RobotRole.
std::string ProcessRole(std::string_view topic, int first_robot);
/// The role of the world's writer of the world_state shard of the agent process whose first
/// robot is `first_robot`: "world_state_<first_robot>".
std::string WorldShardRole(int first_robot);
/// The role of the learner's policy writer.
inline constexpr std::string_view kPolicyRole = "policy";

/// Robot i's samples of one topic, accepted only from the writer in RobotRole(topic, i)'s file.
class TrustedRobotWriters {
 public:
  TrustedRobotWriters(const std::filesystem::path& identities, std::string_view topic, int robots);
  /// Whether robot `robot_id`'s sample came from its own writer; false (refused) for an id
  /// outside 0..robots-1.
  bool Accept(dds_entity_t reader, std::uint32_t robot_id, dds_instance_handle_t writer);

 private:
  std::vector<TrustedWriter> writers_;
};

/// swarm/command batches (idl/formation_convert.hpp, CommandBatch), accepted only from the
/// writer in ProcessRole("command", first)'s file of the agent process whose first robot is the
/// batch's key, and only when every robot the batch names is that process's
/// (core::config::AgentProcessRanges): a command for robot i comes only from the process that
/// owns i.
class TrustedCommandWriters {
 public:
  TrustedCommandWriters(const std::filesystem::path& identities,
                        const std::vector<core::config::RobotRange>& processes);
  /// nullopt when `batch` (well formed: robot ids ascending), which `reader` received from
  /// `writer`, may be taken; else its refusal (reason foreign) saying why: no agent process
  /// starts at its key, its writer does not hold the process's role, or it names a robot of
  /// another process.
  std::optional<Rejection> Check(dds_entity_t reader, const CommandBatch& batch,
                                 dds_instance_handle_t writer);

 private:
  struct Process {
    core::config::RobotRange robots;
    TrustedWriter writer;
  };
  std::vector<Process> processes_;
  std::vector<int> process_at_;  ///< by robot id: the process it is the first robot of, or -1
};

/// This run's run_control, from the orchestrator only: START and STOP, once seen, stay seen.
/// Samples of other runs are ignored; those of another writer are refused and counted.
class RunControlWatch {
 public:
  RunControlWatch(const Reader<swarm_wire_RunControl>& reader, std::uint64_t run_id,
                  const std::filesystem::path& identities)
      : reader_(reader), run_id_(run_id), orchestrator_(IdentityFile(identities, "run_control")) {}
  /// Takes what arrived.
  void Poll();
  bool Started() const { return started_; }
  /// Polls and tells whether STOP has arrived.
  bool StopReceived() {
    Poll();
    return stopped_;
  }
  std::uint64_t Refused() const { return orchestrator_.Refused(); }

 private:
  const Reader<swarm_wire_RunControl>& reader_;
  std::uint64_t run_id_;
  TrustedWriter orchestrator_;
  bool started_{false};
  bool stopped_{false};
};

}  // namespace swarm::wire
