foothold_test(geometry_tests
  SOURCES surface_test.cc surface_json_test.cc
  LIBS foothold::geometry)
