# The python bench scripts of bench/swarm/: argument handling and a short real run.
add_test(NAME bench.scale_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale_sweep_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(bench.scale_sweep PROPERTIES LABELS bench TIMEOUT 300)
