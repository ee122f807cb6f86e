# K-step reachability map tests: brute-force reference, properties, queries through an
# independent plan checker, serialisation, build options.
foothold_test(kstep_test
  SOURCES
    build_test.cc
    discretize_test.cc
    map_test.cc
    naive_map.cc
    plan_checker.cc
    plan_test.cc
    serialization_test.cc
    test_surfaces.cc
  LIBS foothold::kstep foothold::geometry absl::str_format)
