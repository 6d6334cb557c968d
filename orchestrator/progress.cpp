#include "orchestrator/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace swarm::orchestrator {

ProgressLine::ProgressLine(const std::string& mode, int episodes)
    : enabled_(mode == "on" || (mode == "auto" && isatty(STDERR_FILENO) == 1)),
      episodes_(episodes),
      last_draw_(std::chrono::steady_clock::now()) {}

void ProgressLine::Update(int episode, std::int64_t total_ticks, int collisions) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - last_draw_).count();
  if (dt < 0.25) return;
  const double rate = static_cast<double>(total_ticks - last_ticks_) / dt;
  std::fprintf(stderr, "\r  episode %d/%d  ticks %lld  %.0f ticks/s  collisions %d   ", episode + 1,
               episodes_, static_cast<long long>(total_ticks), rate, collisions);
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = now;
  last_ticks_ = total_ticks;
}

void ProgressLine::Finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace swarm::orchestrator
