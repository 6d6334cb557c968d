# Integration tests: they start the real executables (swarm, swarm-world, swarm-agent) over
# loopback DDS, each run in its own claimed domain. Every test is bounded in time.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(test_integration ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/process_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run_equality.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cdp_client.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/headless_chromium.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/swarm_command.cpp)
target_link_libraries(test_integration PRIVATE bnl_wire bnl_orchestrator nlohmann_json::nlohmann_json
  GTest::gtest_main bnl_warnings)
target_compile_definitions(test_integration PRIVATE
  BNL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BNL_BINARY_DIR="${CMAKE_BINARY_DIR}")
# `ninja && ctest` must find fresh binaries.
add_dependencies(test_integration swarm swarm-world swarm-agent swarm-learner)
if(TARGET bnl-bench)
  add_dependencies(test_integration bnl-bench)
endif()
gtest_discover_tests(test_integration DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS integration TIMEOUT 240)
