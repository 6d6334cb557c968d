#include "orchestrator/observer_file.hpp"

#include <signal.h>

#include <cerrno>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "idl/files/file_write.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path ObserverFilePath(const fs::path& run_dir) { return run_dir / "observe.json"; }

ObserverInfo ReadObserverFile(const fs::path& run_dir) {
  const fs::path path = ObserverFilePath(run_dir);
  std::ifstream in(path);
  if (!in) {
    throw ObserverFileError(path.string() +
                            ": no such file: no run is running in this folder (a running "
                            "`swarm run` writes it and removes it when it ends)");
  }
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  ObserverInfo info;
  try {
    info.pid = j.at("pid").get<pid_t>();
    info.transport = j.at("transport").get<std::string>();
    if (!j.at("live_view").is_null()) info.live_view = j.at("live_view").get<std::string>();
    if (!j.at("dds").is_null()) {
      const json& d = j.at("dds");
      ObservedDds dds;
      dds.domain_id = d.at("domain_id").get<int>();
      if (!d.at("network_namespace").is_null()) {
        dds.network_namespace = d.at("network_namespace").get<std::string>();
      }
      dds.run_id = std::stoull(d.at("run_id").get<std::string>());
      dds.robots = d.at("robots").get<int>();
      dds.secure = d.at("secure").get<bool>();
      dds.observer_cyclone_xml = d.at("observer_cyclone_xml").get<std::string>();
      info.dds = dds;
    }
  } catch (const std::exception& e) {
    throw ObserverFileError(path.string() + ": malformed (" + e.what() + ")");
  }
  if (info.pid <= 0 || (kill(info.pid, 0) != 0 && errno == ESRCH)) {
    throw ObserverFileError(path.string() + ": the run (pid " + std::to_string(info.pid) +
                            ") is no longer running");
  }
  return info;
}

ObserverFile::ObserverFile(const fs::path& run_dir, const ObserverInfo& info)
    : path_(ObserverFilePath(run_dir)) {
  json j;
  j["pid"] = info.pid;
  j["transport"] = info.transport;
  j["live_view"] = info.live_view.empty() ? json(nullptr) : json(info.live_view);
  j["dds"] = nullptr;
  if (info.dds) {
    const ObservedDds& d = *info.dds;
    j["dds"] = {{"domain_id", d.domain_id},
                {"network_namespace",
                 d.network_namespace.empty() ? json(nullptr) : json(d.network_namespace)},
                {"run_id", std::to_string(d.run_id)},
                {"robots", d.robots},
                {"secure", d.secure},
                {"observer_cyclone_xml", d.observer_cyclone_xml}};
  }
  runfiles::WriteFileAtomically(path_, j.dump(2) + "\n");
}

ObserverFile::~ObserverFile() {
  std::error_code ignored;  // already gone (a --force of another run): nothing to undo
  fs::remove(path_, ignored);
}

}  // namespace swarm::orchestrator
