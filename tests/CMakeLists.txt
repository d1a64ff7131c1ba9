include(GoogleTest)

# Test support: where the tests find ../shared and tests/data.
add_library(orc_test_support STATIC support/test_data.cc)
target_include_directories(orc_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(orc_test_support PRIVATE
  ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(orc_test_support PUBLIC GTest::gtest)

# The sample fleet's boats through lpp and riganal in memory.
add_library(orc_sample_stages STATIC support/sample_stages.cc)
target_include_directories(orc_sample_stages PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(orc_sample_stages PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(orc_sample_stages PUBLIC orc_rig orc_lpp orc_offsets orc_boat orc_rules)

# orc_test(name SOURCES a.cc b.cc DEPS libs...): one GoogleTest executable,
# its cases registered with CTest one by one, named after the library they
# test (the name up to its first _): lpp_tool_test's cases are
# lpp.<Suite>.<Case>, so that `ctest -R '^lpp\.'` runs every lpp test.
function(orc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  string(REGEX REPLACE "_.*" "" library ${name})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${ORC_WARNINGS})
  target_link_libraries(${name} PRIVATE orc_test_support GTest::gtest_main ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${ORC_UNITY_BUILD}
                                           UNITY_BUILD_BATCH_SIZE ${ORC_UNITY_BATCH})
  gtest_discover_tests(${name} TEST_PREFIX "${library}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(e2e)

orc_test(core_test
  SOURCES core/interpolation_test.cc core/sha256_test.cc core/text_test.cc core/solve1d_test.cc
  DEPS orc_core)
orc_test(io_test
  SOURCES io/stage_file_test.cc io/text_input_test.cc io/atomic_file_test.cc io/output_paths_test.cc io/partners_test.cc
  DEPS orc_io orc_rules)
orc_test(rules_test
  SOURCES rules/stand_ins_test.cc rules/rules_read_test.cc
  DEPS orc_rules orc_io orc_proto)
target_compile_definitions(rules_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
orc_test(offsets_test
  SOURCES offsets/off_parser_test.cc offsets/hullgen_test.cc
  DEPS orc_offsets)

orc_test(boat_test
  SOURCES boat/boat_file_test.cc boat/plausibility_test.cc
  DEPS orc_boat)
target_compile_definitions(boat_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

orc_test(rig_test
  SOURCES rig/sail_geometry_test.cc rig/spinnaker_test.cc rig/coefficients_test.cc
          rig/rig_model_test.cc rig/riganal_test.cc rig/robustness_test.cc rig/lpp_adapter_test.cc
  DEPS orc_rig)
target_compile_definitions(rig_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
orc_test(rating_test
  SOURCES rating/continuous_polar_test.cc rating/single_numbers_test.cc rating/da_nmp_test.cc
          rating/da_feed_test.cc rating/rating_inputs_test.cc
  DEPS orc_rating orc_feed orc_certificate orc_rules)
orc_test(feed_test
  SOURCES feed/csv_test.cc feed/feed_reader_test.cc feed/recompute_test.cc
          feed/feed_agreement_test.cc
  DEPS orc_feed)
orc_test(feed_boats_test
  SOURCES feed/boats_test.cc
  DEPS orc_feed)
orc_test(hull_test
  SOURCES hull/analytic_hulls.cc hull/polygon_test.cc hull/immersion_test.cc hull/sections_test.cc
  DEPS orc_hull orc_rules)
orc_test(lpp_test
  SOURCES hull/analytic_hulls.cc lpp/formulas_test.cc lpp/analytic_test.cc lpp/run_lpp_test.cc
  DEPS orc_lpp orc_hull orc_rules)
target_sources(lpp_test PRIVATE lpp/sysser_test.cc lpp/boat_inputs_test.cc)
target_link_libraries(lpp_test PRIVATE orc_boat orc_rig)
orc_test(lpp_tool_test
  SOURCES hull/analytic_hulls.cc lpp/lpp_tool_test.cc
  DEPS orc_offsets orc_io orc_proto)
target_compile_definitions(lpp_tool_test PRIVATE ORC_BIN_DIR="$<TARGET_FILE_DIR:lpp>")
add_dependencies(lpp_tool_test lpp off2hull)
orc_test(solver_test
  SOURCES solver/qp_test.cc solver/equilibrium_test.cc solver/optimizer_test.cc
          solver/polar_solver_test.cc
  DEPS orc_solver)
orc_test(scoring_test
  SOURCES scoring/score_test.cc
  DEPS orc_scoring orc_rules)
orc_test(certificate_test
  SOURCES certificate/certify_test.cc certificate/fleet_certificate_test.cc
  DEPS orc_certificate orc_feed orc_rules orc_sample_stages)
# A test helper, kept out of bin/ beside the tools: its polar is no VPP's.
add_executable(write_synthetic_polar rating/write_synthetic_polar.cc)
target_compile_options(write_synthetic_polar PRIVATE ${ORC_WARNINGS})
target_link_libraries(write_synthetic_polar PRIVATE orc_io)
set_target_properties(write_synthetic_polar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-bin)
add_test(NAME e2e.rating_tools
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/certificate/rating_tools_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR})
orc_test(hydro_test
  SOURCES hydro/sysser_boat.cc hydro/friction_test.cc hydro/propeller_test.cc
          hydro/rr_surfaces_test.cc hydro/rr_network_test.cc hydro/appendage_residuary_test.cc
          hydro/induced_test.cc hydro/transom_test.cc hydro/waves_test.cc hydro/gyradius_test.cc
          hydro/foils_test.cc hydro/hydro_model_test.cc hydro/adapter_test.cc
  DEPS orc_hydro orc_boat orc_rules)
target_compile_definitions(hydro_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
orc_test(hydro_fleet_test
  SOURCES hydro/fleet_test.cc
  DEPS orc_hydro orc_sample_stages)
target_compile_definitions(hydro_fleet_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

orc_test(aero_test
  SOURCES aero/environment_test.cc aero/blanketing_test.cc aero/depowering_test.cc
          aero/sail_set_test.cc aero/effective_height_test.cc aero/windage_test.cc
          aero/aero_model_test.cc aero/rig_adapter_test.cc aero/aero_rules_test.cc
          aero/robustness_test.cc aero/fleet_test.cc aero/lookup_test.cc
  DEPS orc_aero orc_io)
orc_test(vpp_test
  SOURCES vpp/vpp_solve_test.cc vpp/yacht_model_test.cc vpp/special_runs_test.cc
    vpp/no_spinnaker_test.cc vpp/wind_list_test.cc
  DEPS orc_vpp orc_sample_stages)

# A timed run of the aero model's evaluation (not a test).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(aero_bench aero/aero_bench.cc)
  target_compile_options(aero_bench PRIVATE ${ORC_WARNINGS})
  target_link_libraries(aero_bench PRIVATE orc_aero orc_io orc_test_support benchmark::benchmark)
endif()
orc_test(export_test
  SOURCES export/test_polars.cc export/polar_readers.cc export/sailing_polar_test.cc
          export/polar_grid_test.cc export/formats_test.cc export/feed_export_test.cc export/compare_test.cc
  DEPS orc_export orc_feed orc_rules)
add_test(NAME e2e.polar_tools
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/polar_tools_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR})

orc_test(fleet_test
  SOURCES fleet/fleet_test.cc fleet/variation_test.cc fleet/sensitivity_test.cc
  DEPS orc_fleet orc_feed orc_rules orc_sample_stages)
target_compile_definitions(fleet_test PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORC_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# The pipeline's stages, which the sensitivity test runs through Makefile.fleet.
add_dependencies(fleet_test off2hull lpp riganal vpp-solve da-nmp certify)
add_test(NAME e2e.rating_sensitivity_usage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet/sensitivity_tool_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR})

# Generated tables of the rules data: scripts/hydro_tables.py makes them
# again from their sources (those in ../shared when present) and fails when
# lib/rules/orc-2026.txtpb no longer holds them.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME rules.hydro_tables
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/hydro_tables.py check
            ${PROJECT_SOURCE_DIR}/lib/rules/orc-2026.txtpb)
  set_tests_properties(rules.hydro_tables PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(WARNING "python3 not found: the check of the generated rules tables is not run")
endif()
