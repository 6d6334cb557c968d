#include "idl/files/process_failure.hpp"

#include <string>

#include "cli/command_line.hpp"
#include "cli/failure_note.hpp"
#include "idl/files/file_write.hpp"

namespace swarm::runfiles {

int FailureExitStatus(std::string_view program, const std::exception& error) {
  std::string note(program);
  note += ": ";
  note += error.what();
  cli::LeaveFailureNote(note);
  return dynamic_cast<const WriteError*>(&error) != nullptr ? cli::kExitCannotWrite
                                                            : cli::kExitRunFailure;
}

}  // namespace swarm::runfiles
