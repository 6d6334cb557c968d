#include "idl/provenance.hpp"

#include "idl/files/file_write.hpp"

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

std::string WorldShardRole(int first_robot) { return RobotRole("world_state", first_robot); }

TrustedRobotWriters::TrustedRobotWriters(const fs::path& identities, std::string_view topic,
                                         int robots) {
  for (int i = 0; i < robots; ++i) writers_.emplace_back(IdentityFile(identities, RobotRole(topic, i)));
}

bool TrustedRobotWriters::Accept(dds_entity_t reader, std::uint32_t robot_id,
                                 dds_instance_handle_t writer) {
  return robot_id < writers_.size() && writers_[robot_id].Accept(reader, writer);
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
