# Tests of the delivered product: the installed CMake package (a consumer project builds against
# it), the installed programs finding their own data from another folder, the .deb (contents, Depends, the extracted programs run), tools/reproduce.sh's arguments,
# the Fig. 5 comparison script on a tiny budget, the MDP validation protocol's scripts, the
# load-test wrapper of the suite.
add_test(NAME package.install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME package.installed_data
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_data_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME package.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME package.reproduce_arguments
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_args_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME package.mdp_comparison
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mdp_comparison_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME package.mdp_validation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mdp_validation_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(package.install_consumer package.installed_data package.deb package.reproduce_arguments
                     package.mdp_comparison package.mdp_validation
  PROPERTIES LABELS package TIMEOUT 300)
add_test(NAME package.tests_under_load
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/under_load_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(package.tests_under_load PROPERTIES LABELS package TIMEOUT 60)
