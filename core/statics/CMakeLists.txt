# core/statics: static equilibrium with friction cones and torque limits (thesis 4.3.1), the
# Slidable test, Feasible(q) (with the body check of core/ik), and the chapter-2 two-link leg
# analysis. Clp is the reference LP solver; a
# dense simplex sized for these tiny LPs is the fast path, cross-checked against Clp in tests.
foothold_library(foothold_statics
  SOURCES equilibrium.cc feasible.cc lp_clp.cc lp_dense.cc surface_contacts.cc minimum_torque.cc
          margin.cc two_link_leg.cc
  PUBLIC foothold::kinematics foothold::geometry foothold::ik Eigen3::Eigen
  PRIVATE PkgConfig::CLP absl::strings absl::str_format)
