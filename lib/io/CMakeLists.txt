orc_library(orc_io
  SOURCES atomic_file.cc stage_file.cc provenance.cc finite_check.cc text_input.cc output_paths.cc partners.cc
  DEPS orc_core orc_proto protobuf::libprotobuf)
