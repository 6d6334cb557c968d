# CPack: `cpack -G DEB` in the build folder makes bnl-swarm_<version>_<arch>.deb from the install
# rules (cmake/install.cmake, all components in one package, installed under /usr).
# The run-time Depends are computed by dpkg-shlibdeps from the shared libraries the binaries
# link (Cyclone's libddsc0debian, libfcl, libccd, libyaml-cpp, libspdlog, libfmt, libstdc++ ...).
# A package for other machines must be configured with -DBNL_NATIVE=OFF: with -march=native the
# binaries need this machine's CPU.
set(CPACK_PACKAGE_NAME bnl-swarm)
set(CPACK_PACKAGE_VENDOR bnl-swarm)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "DDS-distributed multi-robot formation learning with information-directed exploration")
set(CPACK_PACKAGE_DESCRIPTION
  "Implements Cao et al., Multi-Robot Learning Dynamic Obstacle Avoidance in Formation With \
Information-Directed Exploration: the BNL model, IDS exploration, the paper's experiments and a \
swarm simulator with one Cyclone DDS process per robot, a world and a central learner. Installs \
the swarm and bnl-bench programs, the scenarios and the shipped policy under /usr/share/bnl-swarm, \
and the core C++ libraries with a CMake package (find_package(bnl_swarm) -> bnl_swarm::core).")
set(CPACK_PACKAGE_CONTACT "bnl-swarm <dev@bnl-swarm.local>")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The plots (python3 + matplotlib), --secure (openssl) and the Python package bnl_swarm (in
# /usr/lib/python3/dist-packages: python3 and numpy) are optional at run time; building against
# the CMake package needs Eigen's headers and CMake.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, openssl, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev (>= 3.4), cmake (>= 3.25), g++ (>= 12)")
if(BNL_NATIVE)
  message(STATUS "bnl-swarm: BNL_NATIVE=ON, a .deb made from this build runs only on CPUs like "
    "this one (configure with -DBNL_NATIVE=OFF for a portable package)")
endif()
include(CPack)
