# learner: central replay, training schedule, parameter snapshots (filled in with the learned policy).
bnl_process_folder(learner EXE swarm-learner
  LOGIC_DEPS bnl_core_learning bnl_core_formation
  NODE_DEPS bnl_wire CLI11::CLI11 spdlog::spdlog)
