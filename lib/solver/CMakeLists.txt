orc_library(orc_solver
  SOURCES qp.cc sqp.cc equilibrium.cc optimizer.cc polar_solver.cc
  DEPS orc_core orc_proto)
