# learner: the central learner (experience -> replay -> training -> model versions), checkpoints.
bnl_process_folder(learner EXE swarm-learner
  LOGIC_DEPS bnl_core_learning bnl_core_formation bnl_run_files nlohmann_json::nlohmann_json
  NODE_DEPS bnl_wire bnl_run_files bnl_cli CLI11::CLI11 spdlog::spdlog)
