# world_sim: the authoritative world (bodies, kinematics, FCL collisions, episodes, reward Eq. 16)
# and its result files (written through bnl_run_files: whole rows, errors naming file and reason).
bnl_process_folder(world_sim EXE swarm-world
  LOGIC_DEPS bnl_core_formation bnl_run_files fcl
  NODE_DEPS bnl_wire bnl_run_files bnl_cli CLI11::CLI11 spdlog::spdlog)
