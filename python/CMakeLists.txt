# python/: the Python package bnl_swarm. Its extension module bnl_swarm._core (pybind11, one .cpp
# per concept) and the pure-Python modules in python/bnl_swarm/ are put together in
# <build>/python/bnl_swarm/, so PYTHONPATH=<build>/python imports the package from the build tree;
# `cmake --install` and the .deb put it in Debian's /usr/lib/python3/dist-packages.
# Debian's python3 by default: the package installs into its dist-packages (another interpreter,
# e.g. a pyenv one first on PATH, would build a module that Debian's cannot import).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "bnl-swarm's Python package needs pybind11 and Python 3 headers: "
    "apt-get install -y pybind11-dev python3-pybind11 python3-dev python3-numpy "
    "(tools/install_deps.sh), or configure with -DBNL_PYTHON=OFF to build without it")
endif()

# The interpreter the tests run (tests/python/CMakeLists.txt).
set(BNL_PYTHON3 ${Python3_EXECUTABLE} CACHE INTERNAL "python3 the package is built for")
set(BNL_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/bnl_swarm)
# Debian's path for packages of the system python3 (not site-packages).
set(BNL_PYTHON_INSTALL_DIR lib/python3/dist-packages/bnl_swarm)

file(GLOB bnl_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (the hot loops live in the static libraries; LTO would
# only slow the link on a shared build machine).
pybind11_add_module(bnl_swarm_core MODULE NO_EXTRAS ${bnl_python_sources})
set_target_properties(bnl_swarm_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${BNL_PYTHON_PACKAGE_DIR})
# A shared object can only link position-independent code: the static libraries the module
# links are built with -fPIC (instead of Debian's default -fPIE; the executables link them as
# before). The version script exports the module's entry point only, so the copies of the
# libraries inside it stay private to it.
set(bnl_python_libraries bnl_core_math bnl_core_learning bnl_core_envs bnl_core_control
  bnl_core_config bnl_core_formation bnl_run_files bnl_cli bnl_world_sim bnl_robot_agent bnl_learner)
set_target_properties(${bnl_python_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_options(bnl_swarm_core PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/module_symbols.map)
set_property(TARGET bnl_swarm_core APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/module_symbols.map)
target_include_directories(bnl_swarm_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bnl_swarm_core PRIVATE ${bnl_python_libraries} bnl_warnings)

file(GLOB bnl_python_modules CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bnl_swarm/*.py)
set(bnl_python_copies)
foreach(module ${bnl_python_modules})
  get_filename_component(name ${module} NAME)
  add_custom_command(OUTPUT ${BNL_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${module} ${BNL_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${module} COMMENT "bnl_swarm: ${name}")
  list(APPEND bnl_python_copies ${BNL_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(bnl_swarm_python ALL DEPENDS ${bnl_python_copies} bnl_swarm_core)

install(TARGETS bnl_swarm_core LIBRARY DESTINATION ${BNL_PYTHON_INSTALL_DIR} COMPONENT runtime)
install(FILES ${bnl_python_modules} DESTINATION ${BNL_PYTHON_INSTALL_DIR} COMPONENT runtime)

