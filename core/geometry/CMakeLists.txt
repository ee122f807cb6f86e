foothold_library(foothold_geometry
  SOURCES free_segment_tester.cc primitives.cc surface.cc make_surface.cc surface_json.cc
  PUBLIC foothold::common Eigen3::Eigen absl::status absl::statusor
  PRIVATE foothold::text absl::strings nlohmann_json::nlohmann_json)
