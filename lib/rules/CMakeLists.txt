# The default rules data is compiled in from orc-2026.txtpb, encoded as
# binary protobuf at build time.
set(ORC_RULES_FILE ${CMAKE_CURRENT_SOURCE_DIR}/orc-2026.txtpb)
set(ORC_RULES_CC ${PROJECT_BINARY_DIR}/gen/lib/rules/default_rules_data.cc)
# protoc writes into the output's folder, which Ninja makes for an output
# and the Makefile generators do not: it is made here.
get_filename_component(ORC_RULES_CC_DIR ${ORC_RULES_CC} DIRECTORY)
add_custom_command(
  OUTPUT ${ORC_RULES_CC}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ORC_RULES_CC_DIR}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${ORC_RULES_FILE} -DOUTPUT=${ORC_RULES_CC}
          -DPROTOC=$<TARGET_FILE:protobuf::protoc> -DDESCRIPTORS=${ORC_DESCRIPTOR_SET}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${ORC_RULES_FILE} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake ${ORC_DESCRIPTOR_SET}
  COMMENT "Embedding the default rules data")
orc_library(orc_rules
  SOURCES rules.cc rules_read.cc stand_ins.cc ${ORC_RULES_CC}
  DEPS orc_io)
