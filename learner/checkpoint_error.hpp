#pragma once
/// The two ways a checkpoint can fail: it cannot be used (read side), or it cannot be written.

#include <stdexcept>

namespace swarm::learner {

/// A checkpoint that cannot be used: unreadable, corrupt, foreign, of another format version,
/// or not fitting the run. what() is one line for the user naming the file and what is wrong.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A checkpoint that could not be written (no space, no permission, I/O error). what() names the
/// file and the reason (strerror). The checkpoint that was there before is left as it was.
class CheckpointWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swarm::learner
