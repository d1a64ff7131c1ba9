# Fleet-level work above the stages (namespace orc::fleet): the fleet run's
# reports and diffs, variants of a boat run through Makefile.fleet, rating
# sensitivity.
orc_library(orc_fleet
  SOURCES fleet_run.cc numbers.cc stats.cc svg_plot.cc page.cc report.cc diff.cc
          variation.cc fleet_make.cc sensitivity.cc sensitivity_report.cc
  DEPS orc_certificate orc_boat orc_offsets orc_rules orc_io orc_core orc_proto)
