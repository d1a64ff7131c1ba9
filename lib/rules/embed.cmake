# Encodes the rules text file as binary protobuf with protoc (so that a stage
# parses 350 KB of binary at start, ~1 ms, rather than 425 KB of text,
# ~20 ms) and writes the bytes as a C++ array.
execute_process(
  COMMAND ${PROTOC} --descriptor_set_in=${DESCRIPTORS} --encode=orc.v1.Rules
  INPUT_FILE ${INPUT}
  OUTPUT_FILE ${OUTPUT}.bin
  ERROR_VARIABLE error
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${INPUT} does not parse as orc.v1.Rules: ${error}")
endif()
file(READ ${OUTPUT}.bin hex HEX)
file(SIZE ${OUTPUT}.bin size)
# The identity's digest too (protoc writes fields in number order, as the
# deterministic serialization does; tests/io/text_input_test.cc compares).
file(SHA256 ${OUTPUT}.bin digest)
file(REMOVE ${OUTPUT}.bin)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
file(WRITE ${OUTPUT}
  "// Generated from lib/rules/orc-2026.txtpb by lib/rules/embed.cmake.\n"
  "#include <cstddef>\n"
  "#include <string_view>\n"
  "namespace orc::rules {\n"
  "extern const char kDefaultRulesBinary[] = {${bytes}};\n"
  "extern const std::size_t kDefaultRulesBinarySize = ${size};\n"
  "extern const char kDefaultRulesSha256[] = \"${digest}\";\n"
  "extern const std::string_view kDefaultRulesPath = \"lib/rules/orc-2026.txtpb\";\n"
  "}\n")
