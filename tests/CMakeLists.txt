# One GoogleTest executable per source folder: tests/<folder>/*_test.cpp -> test_<folder>.
find_package(GTest REQUIRED)
include(GoogleTest)

function(bnl_test_folder dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" name "test_${dir}")
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main bnl_warnings)
  target_compile_definitions(${name} PRIVATE
    BNL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BNL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

bnl_test_folder(core/math DEPS bnl_core_math)
bnl_test_folder(core/learning DEPS bnl_core_learning bnl_core_envs)
# The HalfCheetah model tests read the compiled MuJoCo model's fields.
bnl_test_folder(core/envs DEPS bnl_core_envs mujoco::mujoco)
bnl_test_folder(core/control DEPS bnl_core_control)
bnl_test_folder(core/config DEPS bnl_core_config)
bnl_test_folder(core/formation DEPS bnl_core_formation)
bnl_test_folder(world_sim DEPS bnl_world_sim)
bnl_test_folder(robot_agent DEPS bnl_robot_agent bnl_wire)
bnl_test_folder(learner DEPS bnl_learner bnl_run_files)
bnl_test_folder(orchestrator DEPS bnl_orchestrator)
bnl_test_folder(idl/files DEPS bnl_run_files)
bnl_test_folder(idl DEPS bnl_wire)
bnl_test_folder(cli DEPS bnl_cli)

# The installed package, the .deb and tools/reproduce.sh.
add_subdirectory(package)

# The bench scripts (bench/swarm/scale_sweep.py).
add_subdirectory(bench)

# The plot scripts of tools/ (their arithmetic).
add_subdirectory(tools)
# The Python package (python/, tests/python/).
if(BNL_PYTHON)
  add_subdirectory(python)
endif()

# Integration tests over loopback DDS: they start the real executables.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
