# Polars out to sailors' software (namespace orc::polars).
orc_library(orc_export
  SOURCES sailing_polar.cc polar_grid.cc polar_export.cc format_csv.cc format_expedition.cc
          format_grid.cc format_json.cc polar_compare.cc compare_svg.cc compare_html.cc
  DEPS orc_certificate orc_rating orc_io orc_core orc_proto)
