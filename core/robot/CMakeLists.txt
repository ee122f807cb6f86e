# core/robot: the planar robot model, its URDF + contact-sidecar import, the default skeleton5.
# tinyxml comes with liburdfdom-dev; it lets the import name chain errors urdfdom only logs.
find_library(FOOTHOLD_TINYXML_LIBRARY tinyxml REQUIRED)
# urdfdom reports to console_bridge; the import silences it (it would echo user text to stderr).
find_library(FOOTHOLD_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
foothold_library(foothold_robot
  SOURCES model.cc skeleton5.cc urdf_import.cc urdf_numbers.cc urdf_structure.cc
  PUBLIC foothold::common Eigen3::Eigen absl::status absl::statusor
  PRIVATE foothold::text absl::strings nlohmann_json::nlohmann_json ${urdfdom_LIBRARIES}
          ${FOOTHOLD_TINYXML_LIBRARY} ${FOOTHOLD_CONSOLE_BRIDGE_LIBRARY})
target_include_directories(foothold_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
