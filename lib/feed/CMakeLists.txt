orc_library(orc_feed
  SOURCES csv.cc feed_record.cc feed_reader.cc json_feed.cc csv_feed.cc import.cc recompute.cc
          boat_design.cc boats.cc
  DEPS orc_rating orc_lpp orc_rig orc_offsets orc_boat orc_rules orc_io orc_proto)
