#include "idl/provenance.hpp"

#include "idl/files/file_write.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarm::wire {

namespace fs = std::filesystem;

std::string GuidText(const dds_guid_t& guid) {
  std::string out;
  char byte[3];
  for (unsigned char b : guid.v) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    out += byte;
  }
  return out;
}

std::string EntityGuid(dds_entity_t entity) {
  dds_guid_t guid;
  CheckDds(dds_get_guid(entity, &guid), "dds_get_guid");
  return GuidText(guid);
}

std::string PublicationGuid(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader, publication);
  if (e == nullptr) return "";
  const std::string guid = GuidText(e->key);
  dds_builtintopic_free_endpoint(e);
  return guid;
}

fs::path IdentityFile(const fs::path& identities, const std::string& role) {
  return identities / (role + ".guid");
}

void DeclareIdentity(const fs::path& file, dds_entity_t writer) {
  // The run folder's one atomic writer: a full disk is a WriteError naming the file and why
  // (a restarted process must not go on with an empty identity that every reader refuses).
  runfiles::WriteFileAtomically(file, EntityGuid(writer) + "\n");
}

namespace {

std::string ReadIdentity(const fs::path& file) {
  std::ifstream in(file);
  std::string guid;
  in >> guid;
  return guid;
}

}  // namespace

bool TrustedWriter::Accept(dds_entity_t reader, dds_instance_handle_t writer) {
  if (trusted_ && *trusted_ == writer) return true;
  // Writers refused before stay refused until the role's file changes (a restart).
  std::error_code ec;
  const fs::file_time_type stamp = fs::last_write_time(file_, ec);
  if (stamp != checked_at_) {
    refused_writers_.clear();
    checked_at_ = stamp;
  }
  if (!refused_writers_.count(writer)) {
    const std::string holder = ReadIdentity(file_);
    if (!holder.empty() && PublicationGuid(reader, writer) == holder) {
      replaced_ = trusted_.has_value();
      trusted_ = writer;
      return true;
    }
    refused_writers_.insert(writer);
  }
  ++refused_;
  return false;
}

bool TrustedWriter::TakeReplaced() {
  const bool r = replaced_;
  replaced_ = false;
  return r;
}

std::string RobotRole(std::string_view topic, int robot_id) {
  return std::string(topic) + "_" + std::to_string(robot_id);
}

std::string ProcessRole(std::string_view topic, int first_robot) {
  return RobotRole(topic, first_robot);
}

std::string WorldShardRole(int first_robot) { return RobotRole("world_state", first_robot); }

TrustedRobotWriters::TrustedRobotWriters(const fs::path& identities, std::string_view topic,
                                         int robots) {
  for (int i = 0; i < robots; ++i) writers_.emplace_back(IdentityFile(identities, RobotRole(topic, i)));
}

bool TrustedRobotWriters::Accept(dds_entity_t reader, std::uint32_t robot_id,
                                 dds_instance_handle_t writer) {
  return robot_id < writers_.size() && writers_[robot_id].Accept(reader, writer);
}

TrustedCommandWriters::TrustedCommandWriters(
    const fs::path& identities, const std::vector<core::config::RobotRange>& processes) {
  int robots = 0;
  for (const core::config::RobotRange& r : processes) {
    robots = std::max(robots, r.first_robot + r.robot_count);
  }
  process_at_.assign(static_cast<std::size_t>(robots), -1);
  for (const core::config::RobotRange& r : processes) {
    process_at_[static_cast<std::size_t>(r.first_robot)] = static_cast<int>(processes_.size());
    processes_.push_back(
        {r, TrustedWriter(IdentityFile(identities, ProcessRole("command", r.first_robot)))});
  }
}

std::optional<Rejection> TrustedCommandWriters::Check(dds_entity_t reader,
                                                      const CommandBatch& batch,
                                                      dds_instance_handle_t writer) {
  const auto key = static_cast<std::size_t>(batch.first_robot);
  if (batch.first_robot < 0 || key >= process_at_.size() || process_at_[key] < 0) {
    return Rejection{runfiles::DropReason::kForeign,
                     "no agent process starts at robot " + std::to_string(batch.first_robot)};
  }
  Process& p = processes_[static_cast<std::size_t>(process_at_[key])];
  // Named only in a refusal: an accepted batch (every tick's) builds no string.
  const auto role = [&] { return ProcessRole("command", batch.first_robot); };
  if (!p.writer.Accept(reader, writer)) {
    return Rejection{runfiles::DropReason::kForeign,
                     "its writer is not the one named in the run's " + role() + " identity file"};
  }
  // Ids ascend (FromWire): the first and the last bound them all.
  if (!batch.commands.empty()) {
    const int lowest = batch.commands.front().robot_id;
    const int highest = batch.commands.back().robot_id;
    const int end = p.robots.first_robot + p.robots.robot_count;
    if (lowest < p.robots.first_robot || highest >= end) {
      const int outside = lowest < p.robots.first_robot ? lowest : highest;
      return Rejection{runfiles::DropReason::kForeign,
                       "the batch of " + role() + " (robots " +
                           std::to_string(p.robots.first_robot) + ".." + std::to_string(end - 1) +
                           ") names robot " + std::to_string(outside) +
                           ", which another agent process holds"};
    }
  }
  return std::nullopt;
}

void RunControlWatch::Poll() {
  reader_.TakeAllWithInfo([&](const swarm_wire_RunControl& m, const dds_sample_info_t& info) {
    if (m.run_id != run_id_ || !orchestrator_.Accept(reader_.get(), info.publication_handle)) {
      return;
    }
    if (m.command == swarm_wire_kControlStart) started_ = true;
    if (m.command == swarm_wire_kControlStop) stopped_ = true;
  });
}

}  // namespace swarm::wire
