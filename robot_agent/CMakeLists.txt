# robot_agent: one process per formation robot (consensus Eq. 13 + policy correction Eq. 14).
bnl_process_folder(robot_agent EXE swarm-agent
  LOGIC_DEPS bnl_core_formation bnl_core_learning
  NODE_DEPS bnl_learner bnl_wire bnl_run_files bnl_cli CLI11::CLI11 spdlog::spdlog)
