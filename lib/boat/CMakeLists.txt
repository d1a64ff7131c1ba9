orc_library(orc_boat
  SOURCES boat_file.cc validate.cc defaults.cc features.cc plausibility.cc
  DEPS orc_io orc_rules)
