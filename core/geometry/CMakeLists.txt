add_library(foothold_geometry
  free_segment_tester.cc
  primitives.cc
  surface.cc
  make_surface.cc
  surface_json.cc)
add_library(foothold::geometry ALIAS foothold_geometry)
target_include_directories(foothold_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_geometry
  PUBLIC Eigen3::Eigen absl::status absl::statusor
  PRIVATE foothold_text absl::strings nlohmann_json::nlohmann_json)
foothold_strict(foothold_geometry)
