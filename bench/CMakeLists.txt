# Benchmarks (Google Benchmark): run build/bin/lpp_bench.
add_executable(lpp_bench lpp_bench.cc)
target_compile_options(lpp_bench PRIVATE ${ORC_WARNINGS})
target_link_libraries(lpp_bench PRIVATE orc_lpp orc_offsets orc_rules benchmark::benchmark)

# run build/bin/hydro_bench: one evaluation of the hydro model, and its construction.
add_executable(hydro_bench hydro_bench.cc ${PROJECT_SOURCE_DIR}/tests/hydro/sysser_boat.cc)
target_compile_options(hydro_bench PRIVATE ${ORC_WARNINGS})
target_link_libraries(hydro_bench PRIVATE orc_hydro orc_rules benchmark::benchmark)

# run build/bin/vpp_bench: each sample boat's whole polar (RunVppSolve).
add_executable(vpp_bench vpp_bench.cc)
target_compile_options(vpp_bench PRIVATE ${ORC_WARNINGS})
target_link_libraries(vpp_bench PRIVATE orc_vpp orc_sample_stages benchmark::benchmark)
target_compile_definitions(vpp_bench PRIVATE ORC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
