# A project outside bnl-swarm that uses its installed CMake package (tests/package/install_test.sh
# configures it with CMAKE_PREFIX_PATH pointing at a fresh `cmake --install` prefix).
cmake_minimum_required(VERSION 3.25)
project(bnl_swarm_consumer LANGUAGES CXX)

find_package(bnl_swarm 0.1 CONFIG REQUIRED)

add_executable(fit_line fit_line.cpp)
target_link_libraries(fit_line PRIVATE bnl_swarm::core)
