#include "swarm_command.hpp"

namespace swarm::integration {

ProcessResult Swarm(const std::vector<std::string>& args, std::chrono::seconds timeout) {
  std::vector<std::string> argv = {kSwarm};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--progress", "off"});
  return RunProcess(argv, timeout);
}

}  // namespace swarm::integration
