orc_library(orc_fleet
  SOURCES fleet_run.cc numbers.cc stats.cc svg_plot.cc page.cc report.cc diff.cc
  DEPS orc_certificate orc_io orc_core orc_proto)
