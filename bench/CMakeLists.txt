# bench/: the `bnl-bench` CLI (paper experiments, sources in bench/bnl_bench/) and the Google
# Benchmark micro-benchmarks (bench/micro/*_bench.cpp and its main.cpp -> bnl-micro-bench).
find_package(benchmark REQUIRED)

file(GLOB micro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*_bench.cpp)
if(micro_sources)
  add_executable(bnl-micro-bench ${micro_sources} ${CMAKE_CURRENT_SOURCE_DIR}/micro/main.cpp)
  target_link_libraries(bnl-micro-bench PRIVATE bnl_core_learning bnl_core_envs bnl_core_control
    bnl_core_math benchmark::benchmark bnl_cli bnl_warnings)
  # inproc_bench.cpp: the in-process runner on configs/scenarios/scale_*.yaml
  target_link_libraries(bnl-micro-bench PRIVATE bnl_orchestrator bnl_run_files)
  target_compile_definitions(bnl-micro-bench PRIVATE BNL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bnl_bench/*.cpp)
if(cli_sources)
  add_executable(bnl-bench ${cli_sources})
  target_link_libraries(bnl-bench PRIVATE bnl_core_learning bnl_core_envs bnl_core_control
    bnl_core_math bnl_cli CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads bnl_warnings)
endif()
