# End-to-end tests: the executables and the fleet Makefile.
# Every executable tools/CMakeLists.txt declares must be there.
get_property(orc_tools GLOBAL PROPERTY ORC_TOOLS)
list(JOIN orc_tools " " orc_tools)
add_test(NAME e2e.tools
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          "${orc_tools}")
add_test(NAME e2e.vpp_solve
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vpp_solve_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.start_independence
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/start_independence_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.partners
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/partners_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.messages
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/messages_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.example_race
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_race_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.example_race PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME e2e.fleet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.fleet PROPERTIES RUN_SERIAL ON)
add_test(NAME e2e.rules_edit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rules_edit_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.rules_edit PROPERTIES RUN_SERIAL ON TIMEOUT 300)
add_test(NAME e2e.fleet_robustness
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet_robustness_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.fleet_robustness PROPERTIES RUN_SERIAL ON TIMEOUT 300)
add_test(NAME e2e.feed_fleet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/feed_fleet_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.feed_fleet PROPERTIES RUN_SERIAL ON TIMEOUT 300)
add_test(NAME e2e.feed_regressions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/feed_regressions_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.feed_regressions PROPERTIES RUN_SERIAL ON SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME e2e.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.slurm PROPERTIES RUN_SERIAL ON SKIP_RETURN_CODE 77 TIMEOUT 1800)
add_test(NAME e2e.layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
# Every many-digit literal of the unit tests has a source (docs/conventions.md).
add_test(NAME e2e.test_literals
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_literals_test.sh ${PROJECT_SOURCE_DIR})
# The committed fixtures that are stage outputs are what the stages make today.
add_test(NAME e2e.fixtures
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/regenerate-fixtures.sh --check ${CMAKE_BINARY_DIR}/bin)
add_test(NAME e2e.print
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/print_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.print PROPERTIES SKIP_RETURN_CODE 77)
# The tree is formatted with .clang-format (skipped without clang-format).
add_test(NAME e2e.format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(e2e.format PROPERTIES SKIP_RETURN_CODE 2)
# Computed against published on a fixed sample of the shared feed (docs/fidelity.md).
add_test(NAME e2e.fidelity
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(e2e.fidelity PROPERTIES RUN_SERIAL ON SKIP_RETURN_CODE 77 TIMEOUT 900)
