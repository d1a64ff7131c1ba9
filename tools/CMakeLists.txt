# One thin main per executable (docs/conventions.md): parse options, read, call one
# library function, write, report.
# The commit for --version, checked at every build, rewritten when it changes.
add_custom_target(orc_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${PROJECT_BINARY_DIR}/gen/commit.cc -P ${CMAKE_CURRENT_SOURCE_DIR}/common/commit.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/gen/commit.cc
  VERBATIM)
add_library(orc_tool STATIC common/tool.cc ${PROJECT_BINARY_DIR}/gen/commit.cc)
add_dependencies(orc_tool orc_commit)
target_include_directories(orc_tool PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/gen)
target_compile_options(orc_tool PRIVATE ${ORC_WARNINGS})
target_link_libraries(orc_tool PUBLIC orc_rules orc_core CLI11::CLI11)

# Every executable made with orc_tool is listed in the global property
# ORC_TOOLS, which the end-to-end test checks one by one.
# A main only parses options and calls the libraries, so it is compiled at
# -O1: optimising CLI11's inline code at -O3 took a third of each main's
# compile (tools/score.cc: 15 s of CPU at -O3, 10 s at -O1) for code that
# runs once per process.
function(orc_tool name)
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE ${ORC_WARNINGS} $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_link_libraries(${name} PRIVATE orc_tool ${ARGN})
  set_property(GLOBAL APPEND PROPERTY ORC_TOOLS ${name})
endfunction()

orc_tool(orcdump orc_io)
target_sources(orcdump PRIVATE $<TARGET_OBJECTS:orc_proto_objects>)
orc_tool(off2hull orc_offsets orc_io)

orc_tool(lpp orc_lpp orc_rig orc_boat orc_rules orc_io)
orc_tool(hullgen orc_offsets orc_io)
orc_tool(riganal orc_rig orc_boat orc_io)
orc_tool(orcfeed orc_feed orc_certificate)
orc_tool(score orc_scoring orc_rules)
orc_tool(da-nmp orc_rating orc_rules)
orc_tool(certify orc_certificate orc_rules)
orc_tool(fleet-report orc_fleet)
orc_tool(fleet-diff orc_fleet)
orc_tool(vpp-solve orc_vpp orc_certificate orc_boat orc_rules orc_io)
orc_tool(polar-export orc_export orc_rules)
orc_tool(polar-compare orc_export orc_rules)
orc_tool(rating-sensitivity orc_fleet orc_rules)
