# The python scripts of tools/: their arithmetic, tested without drawing (Debian's python3; the
# scripts import matplotlib when loaded, python3-matplotlib of tools/install_deps.sh).
add_test(NAME tools.plot_formation
  COMMAND /usr/bin/python3 -m unittest plot_formation_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.plot_formation PROPERTIES LABELS tools TIMEOUT 60
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1")
add_test(NAME tools.plot_formation_comparison
  COMMAND /usr/bin/python3 -m unittest plot_formation_comparison_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.plot_formation_comparison PROPERTIES LABELS tools TIMEOUT 60
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1")
add_test(NAME tools.plot_unseen_success
  COMMAND /usr/bin/python3 -m unittest plot_unseen_success_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.plot_unseen_success PROPERTIES LABELS tools TIMEOUT 60
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1")
