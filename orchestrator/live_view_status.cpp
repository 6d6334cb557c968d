#include "orchestrator/live_view_status.hpp"

#include <charconv>
#include <cmath>

#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {

namespace {

namespace cf = core::formation;

void AppendNumber(std::string* out, double x) {
  if (!std::isfinite(x)) {  // JSON has no NaN; the world never sends one (FromWire refuses it)
    *out += "null";
    return;
  }
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

// (Appends piece by piece: GCC 12 warns falsely, -Wrestrict, on "\"" + text + "\"".)
void AppendQuoted(std::string* out, const char* text) {
  out->push_back('"');
  out->append(text);
  out->push_back('"');
}

void AppendFrame(std::string* out, const LiveFrame& f) {
  out->append("{\"episode\":").append(std::to_string(f.episode));
  out->append(",\"tick\":").append(std::to_string(f.tick));
  out->append(",\"end\":");
  AppendQuoted(out, world_sim::EpisodeEndName(f.end));
  out->append(",\"policy_version\":").append(std::to_string(f.policy_version));
  out->append(",\"kinds\":[");
  for (std::size_t i = 0; i < f.kinds.size(); ++i) {
    if (i > 0) out->push_back(',');
    out->push_back(f.kinds[i] == cf::BodyKind::kRobot ? '0' : '1');
  }
  *out += "],\"bodies\":[";
  for (std::size_t i = 0; i < f.bodies.size(); ++i) {
    if (i > 0) out->push_back(',');
    AppendNumber(out, f.bodies[i]);
  }
  *out += "]}";
}

}  // namespace

std::string LiveStatusJson(const std::optional<LiveFrame>& frame,
                           const std::vector<cf::EpisodeResult>& finished, std::size_t curve_from,
                           bool running) {
  int success = 0, collision = 0, timeout = 0;
  for (const cf::EpisodeResult& e : finished) {
    success += e.end == cf::EpisodeEnd::kSuccess;
    collision += e.end == cf::EpisodeEnd::kCollision;
    timeout += e.end == cf::EpisodeEnd::kTimeout;
  }
  std::string out = std::string("{\"running\":") + (running ? "true" : "false") + ",\"frame\":";
  if (frame) {
    AppendFrame(&out, *frame);
  } else {
    out += "null";
  }
  out += ",\"finished\":{\"episodes\":" + std::to_string(finished.size()) +
         ",\"success\":" + std::to_string(success) + ",\"collision\":" +
         std::to_string(collision) + ",\"timeout\":" + std::to_string(timeout) + "}";
  out += ",\"policy_version\":" +
         std::to_string(finished.empty() ? 0u : finished.back().policy_version);
  out += ",\"curve_from\":" + std::to_string(curve_from) + ",\"curve\":[";
  for (std::size_t k = curve_from; k < finished.size(); ++k) {
    if (k > curve_from) out.push_back(',');
    const cf::EpisodeResult& e = finished[k];
    out.append("[").append(std::to_string(e.episode)).append(",");
    AppendNumber(&out, e.mean_return);
    out.push_back(',');
    AppendQuoted(&out, world_sim::EpisodeEndName(e.end));
    out.push_back(']');
  }
  out += "]}";
  return out;
}

}  // namespace swarm::orchestrator
