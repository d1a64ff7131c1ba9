orc_library(orc_certificate
  SOURCES certify.cc certify_input.cc certificate_notes.cc measurements.cc dates.cc
          certificate_view.cc view_blocks.cc certificate_html.cc certificate_text.cc html_escape.cc
          svg_parts.cc polar_svg.cc righting_svg.cc
  DEPS orc_rating orc_rig orc_io orc_core orc_proto)
