# idl/files: the run files every process of a run reads or writes besides DDS: the resolved
# config.yaml (strict YAML <-> RunConfig), the world's logs/world_stats.json and the DDS Security
# documents (security_documents.hpp); how every file write fails loudly and whole
# (file_write.hpp) and how a process ends when it cannot (process_failure.hpp). No DDS here.
bnl_folder_library(bnl_run_files ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS bnl_core_config bnl_core_formation bnl_cli yaml-cpp nlohmann_json::nlohmann_json)
