# Fleet-level work above the stages (namespace orc::fleet): variants of a
# boat run through Makefile.fleet, rating sensitivity.
orc_library(orc_fleet
  SOURCES variation.cc fleet_make.cc sensitivity.cc sensitivity_report.cc
  DEPS orc_certificate orc_boat orc_offsets orc_rules orc_io orc_core orc_proto)
