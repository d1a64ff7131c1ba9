orc_library(orc_rig
  SOURCES planform.cc mainsail.cc headsail.cc spinnaker.cc coefficients.cc sail_plan.cc
          windage.cc rig_weights.cc rs_assessment.cc configurations.cc riganal.cc
          sail_inventory.cc lpp_adapter.cc
  DEPS orc_lpp orc_boat orc_rules orc_io orc_core orc_proto)
