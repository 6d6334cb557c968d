# orchestrator: the `swarm` CLI (config loading and validation, launch plan, supervisor,
# in-process runner, run report).
bnl_process_folder(orchestrator EXE swarm
  LOGIC_DEPS bnl_world_sim bnl_robot_agent bnl_learner bnl_run_files bnl_core_formation
    bnl_cli nlohmann_json::nlohmann_json CLI11::CLI11
  NODE_DEPS bnl_wire CLI11::CLI11 spdlog::spdlog)
