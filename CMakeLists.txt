cmake_minimum_required(VERSION 3.25)
project(bnl_swarm VERSION 0.1.0 LANGUAGES C CXX)

# Build options ----------------------------------------------------------------------------------
option(BNL_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(BNL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BNL_BUILD_TESTS "Build the unit and integration tests" ON)
option(BNL_BUILD_BENCH "Build bnl-bench and the micro-benchmarks" ON)
option(BNL_NATIVE "Tune for the build machine (-march=native); binaries are always built where they run" ON)
option(BNL_PYTHON "Build the Python package bnl_swarm (python/; needs pybind11-dev, python3-numpy)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(BNL_CCACHE ccache)
if(BNL_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${BNL_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${BNL_CCACHE})
endif()

# Warnings and sanitizers apply to our targets only (generated IDL code gets its own flags).
add_library(bnl_warnings INTERFACE)
target_compile_options(bnl_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${BNL_WERROR}>:-Werror>)
# GCC 12 reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics (_mm256_undefined_pd) for
# every Eigen reduction under -march=native on this AVX-512 machine (a GCC 12 false positive).
target_compile_options(bnl_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)
if(BNL_NATIVE)
  add_compile_options(-march=native)
endif()
if(BNL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: all from Debian (tools/install_deps.sh) -------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# Helper: one static library from every .cpp in a folder (folders own one concept each, so adding a
# file never needs an edit here). DEPS are linked PUBLIC; a folder with headers only becomes an
# INTERFACE library.
# The include path and the warning flags are for this build only (BUILD_INTERFACE), so that the
# core libraries can be exported (cmake/install.cmake).
function(bnl_folder_library name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE $<BUILD_INTERFACE:bnl_warnings>)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# Helper for a process folder (world_sim, robot_agent, learner, orchestrator): its pure logic
# library `bnl_<folder>` is every .cpp except main.cpp and *_node.cpp (no DDS there); its executable
# EXE is main.cpp plus the *_node.cpp files, linked to the logic library and the DDS wire layer.
function(bnl_process_folder folder)
  cmake_parse_arguments(ARG "" "EXE" "LOGIC_DEPS;NODE_DEPS" ${ARGN})
  set(dir ${PROJECT_SOURCE_DIR}/${folder})
  file(GLOB all CONFIGURE_DEPENDS ${dir}/*.cpp)
  set(logic ${all})
  list(FILTER logic EXCLUDE REGEX ".*/(main|[a-z0-9_]*_node)\\.cpp$")
  set(node ${all})
  list(FILTER node INCLUDE REGEX ".*/(main|[a-z0-9_]*_node)\\.cpp$")
  if(logic)
    add_library(bnl_${folder} STATIC ${logic})
    target_include_directories(bnl_${folder} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(bnl_${folder} PUBLIC ${ARG_LOGIC_DEPS} PRIVATE bnl_warnings)
  else()
    add_library(bnl_${folder} INTERFACE)
    target_include_directories(bnl_${folder} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(bnl_${folder} INTERFACE ${ARG_LOGIC_DEPS})
  endif()
  if(EXISTS ${dir}/main.cpp)
    add_executable(${ARG_EXE} ${node})
    target_link_libraries(${ARG_EXE} PRIVATE bnl_${folder} ${ARG_NODE_DEPS} bnl_warnings)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(idl)
add_subdirectory(cli)
add_subdirectory(world_sim)
add_subdirectory(robot_agent)
add_subdirectory(learner)
add_subdirectory(orchestrator)
if(BNL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BNL_PYTHON)
  add_subdirectory(python)
endif()
if(BNL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules and the exported CMake package (cmake --install), and the .deb (cpack -G DEB).
include(cmake/install.cmake)
include(cmake/package.cmake)
