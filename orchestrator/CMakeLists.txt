# orchestrator: the `swarm` CLI (config loading and validation, launch plan, supervisor,
# in-process runner, run report).
bnl_process_folder(orchestrator EXE swarm
  LOGIC_DEPS bnl_world_sim bnl_robot_agent bnl_learner bnl_run_files bnl_core_formation
    bnl_cli nlohmann_json::nlohmann_json CLI11::CLI11
  NODE_DEPS bnl_wire CLI11::CLI11 spdlog::spdlog)

# replay.html's template (orchestrator/replay_page.hpp), embedded as one string at build time;
# editing the .html re-runs CMake.
set(replay_html ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${replay_html})
file(READ ${replay_html} BNL_REPLAY_PAGE_HTML)
configure_file(replay_page_template.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp
  @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-overlength-strings)
target_sources(bnl_orchestrator PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp)
