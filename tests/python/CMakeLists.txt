# The Python package's tests (tests/python/test_*.py, unittest on Debian's python3) and the two
# examples, run against the package of this build tree (<build>/python) and its swarm program.
set(bnl_python_env
  PYTHONPATH=${CMAKE_BINARY_DIR}/python
  BNL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  BNL_SWARM_BIN=$<TARGET_FILE:swarm>
  PYTHONDONTWRITEBYTECODE=1)
file(GLOB bnl_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${bnl_python_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
    COMMAND ${BNL_PYTHON3} -m unittest -v ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${bnl_python_env}" LABELS python
    TIMEOUT 300)
endforeach()

# The examples with small budgets (their defaults are longer).
set(examples ${PROJECT_SOURCE_DIR}/examples/python)
add_test(NAME python_example_random_formation
  COMMAND ${BNL_PYTHON3} ${examples}/random_formation.py --episodes 1 --max-ticks 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME python_example_cartpole_bnl_ids
  COMMAND ${BNL_PYTHON3} ${examples}/cartpole_bnl_ids.py --steps 600 --eval-episodes 2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_example_random_formation python_example_cartpole_bnl_ids PROPERTIES
  ENVIRONMENT "${bnl_python_env}" LABELS python TIMEOUT 300)

# The installed package (cmake --install into a temporary prefix).
add_test(NAME python_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${BNL_PYTHON3})
set_tests_properties(python_install PROPERTIES LABELS "python;package" TIMEOUT 300)
