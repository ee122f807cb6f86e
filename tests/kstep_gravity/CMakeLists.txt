# Gravity K-step map tests: closed-form pieces, the g = 0 equivalence with core/kstep, and
# every trajectory and plan re-integrated by RK4 (ode_checker).
foothold_test(kstep_gravity_test
  SOURCES
    gravity_test.cc
    ode_checker.cc
    ../kstep/test_surfaces.cc
  LIBS foothold::kstep_gravity foothold::kstep foothold::geometry absl::str_format)
