# The python bench scripts of bench/swarm/: argument handling and a short real run; the
# micro-benchmark binary answers --version like every program and refuses an unknown flag.
add_test(NAME bench.scale_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale_sweep_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(bench.scale_sweep PROPERTIES LABELS bench TIMEOUT 300)
add_test(NAME bench.micro_version COMMAND bnl-micro-bench --version)
set_tests_properties(bench.micro_version PROPERTIES LABELS bench TIMEOUT 30
  PASS_REGULAR_EXPRESSION "^bnl-micro-bench [0-9]+[.][0-9]+[.][0-9]+")
add_test(NAME bench.micro_unknown_flag COMMAND bnl-micro-bench --no-such-flag)
set_tests_properties(bench.micro_unknown_flag PROPERTIES LABELS bench TIMEOUT 30 WILL_FAIL TRUE)
