orc_library(orc_offsets
  SOURCES off_parser.cc off_writer.cc hullgen.cc hullgen_bodies.cc hullgen_integrals.cc
  DEPS orc_core orc_proto)
