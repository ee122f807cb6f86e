# K-step reachability map tests: brute-force reference, properties, queries through an
# independent plan checker, serialisation, build options, and the fast build against the
# previous one (reference_build, also timed by bench_kstep).
add_library(foothold_kstep_reference STATIC reference_build.cc)
target_link_libraries(foothold_kstep_reference PUBLIC foothold::kstep foothold::geometry)
foothold_strict(foothold_kstep_reference)
foothold_test(kstep_test
  SOURCES
    build_test.cc
    building_blocks_test.cc
    discretize_test.cc
    huge_page_reserve_test.cc
    map_test.cc
    naive_map.cc
    plan_checker.cc
    plan_test.cc
    reference_test.cc
    serialization_test.cc
    test_surfaces.cc
  LIBS foothold::kstep foothold_kstep_reference foothold::geometry absl::str_format)
