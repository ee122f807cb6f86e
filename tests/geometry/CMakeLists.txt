foothold_test(geometry_tests
  SOURCES free_segment_tester_test.cc surface_test.cc surface_json_test.cc
  LIBS foothold::geometry absl::str_format)
