# Install rules for the whole project, in one place (included last from the top-level
# CMakeLists.txt; targets are referred to by name). `cmake --install build --prefix P` gives:
#   P/bin/                      swarm, swarm-world, swarm-agent, swarm-learner, bnl-bench
#   P/include/bnl_swarm/core/   the public headers of core/ (included as "core/math/...hpp")
#   P/lib/                      the core static libraries
#   P/lib/cmake/bnl_swarm/      the CMake package: find_package(bnl_swarm CONFIG) -> bnl_swarm::core
#   P/lib/python3/dist-packages/bnl_swarm/  the Python package (python/CMakeLists.txt)
#   P/share/bnl-swarm/          what the binaries read at run time, found relative to bin/:
#                               configs/ (scenarios, experiments), models/, tools/*.py (plots),
#                               data/mushroom/ (bnl-bench bandit's default dataset), idl/swarm.idl
#                               (the run's wire types: generate them for a participant of your own
#                               in any language Cyclone DDS supports)
#   P/share/doc/bnl-swarm/      README.md and docs/ (architecture, config, run folder, benchmarks)
# Components: `development` (headers, libraries, CMake package) and `runtime` (the rest), so that
# `cmake --install build --component development` installs the library alone.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BNL_CORE_LIBRARIES
  bnl_core_math bnl_core_learning bnl_core_envs bnl_core_control bnl_core_config bnl_core_formation)
set(BNL_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/bnl_swarm)
set(BNL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/bnl_swarm)
set(BNL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/bnl-swarm)

# bnl_swarm::core: every core library in one INTERFACE target (bnl_swarm::core inside this build).
add_library(bnl_core INTERFACE)
add_library(bnl_swarm::core ALIAS bnl_core)
set_target_properties(bnl_core PROPERTIES EXPORT_NAME core)
target_link_libraries(bnl_core INTERFACE ${BNL_CORE_LIBRARIES})
target_compile_features(bnl_core INTERFACE cxx_std_20)
# The core archives were compiled with these flags; a consumer must use the same ones, because
# Eigen's alignment (and so its aligned malloc/free pairing and object layouts) follows the ISA.
if(BNL_NATIVE)
  target_compile_options(bnl_core INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()
if(BNL_SANITIZE)
  target_compile_options(bnl_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  target_link_options(bnl_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

install(TARGETS ${BNL_CORE_LIBRARIES} bnl_core EXPORT bnl_swarmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${BNL_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${BNL_INSTALL_INCLUDEDIR}/core
  COMPONENT development FILES_MATCHING PATTERN "*.hpp")
install(EXPORT bnl_swarmTargets NAMESPACE bnl_swarm:: DESTINATION ${BNL_INSTALL_CMAKEDIR}
  COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bnl_swarmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/bnl_swarmConfig.cmake INSTALL_DESTINATION ${BNL_INSTALL_CMAKEDIR})
# 0.x releases break compatibility at every minor version.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/bnl_swarmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/bnl_swarmConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/bnl_swarmConfigVersion.cmake
  DESTINATION ${BNL_INSTALL_CMAKEDIR} COMPONENT development)

# Executables: swarm finds swarm-world, swarm-agent and swarm-learner next to itself.
set(BNL_INSTALLED_PROGRAMS swarm swarm-world swarm-agent swarm-learner)
if(TARGET bnl-bench)
  list(APPEND BNL_INSTALLED_PROGRAMS bnl-bench)
endif()
install(TARGETS ${BNL_INSTALLED_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT runtime)

# Run-time resources: <bin>/../share/bnl-swarm/... is where the binaries look (the plot scripts:
# orchestrator/report.cpp, bench/bnl_bench/plot.cpp; the dataset: bench/bnl_bench/bandit_command).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${BNL_INSTALL_DATADIR}/configs
  COMPONENT runtime FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${BNL_INSTALL_DATADIR}/models
  COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/mushroom DESTINATION ${BNL_INSTALL_DATADIR}/data
  COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ DESTINATION ${BNL_INSTALL_DATADIR}/tools
  COMPONENT runtime FILES_MATCHING PATTERN "*.py"
  PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(FILES ${PROJECT_SOURCE_DIR}/idl/swarm.idl DESTINATION ${BNL_INSTALL_DATADIR}/idl
  COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/bnl-swarm
  COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/bnl-swarm/docs
  COMPONENT runtime)
