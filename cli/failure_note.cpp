#include "cli/failure_note.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace swarm::cli {

void LeaveFailureNote(std::string_view line) {
  const char* fd_text = std::getenv(kFailureNoteEnv);
  if (fd_text == nullptr || std::string_view(fd_text) != std::to_string(kFailureNoteFd)) return;
  std::string note(line.substr(0, kMaxFailureNoteBytes - 1));
  note += '\n';
  // One write(2) of at most PIPE_BUF bytes: the supervisor reads the note whole or not at all.
  [[maybe_unused]] const ssize_t n = write(kFailureNoteFd, note.data(), note.size());
}

}  // namespace swarm::cli
