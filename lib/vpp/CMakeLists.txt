# The yacht boat model of chapter 3 (aero, hydro and stability composed) and
# the vpp-solve stage over the solver.
orc_library(orc_vpp
  SOURCES righting_moment.cc yacht_model.cc runs.cc models.cc vpp_solve.cc report.cc
  DEPS orc_solver orc_aero orc_hydro orc_lpp orc_core orc_proto)
