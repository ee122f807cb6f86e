# core/robot: the planar robot model, its URDF + contact-sidecar import, the default skeleton5.
# tinyxml comes with liburdfdom-dev; it lets the import name chain errors urdfdom only logs.
find_library(FOOTHOLD_TINYXML_LIBRARY tinyxml REQUIRED)
# urdfdom reports to console_bridge; the import silences it (it would echo user text to stderr).
find_library(FOOTHOLD_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
add_library(foothold_robot
  model.cc
  skeleton5.cc
  urdf_import.cc
  urdf_numbers.cc
  urdf_structure.cc)
add_library(foothold::robot ALIAS foothold_robot)
target_include_directories(foothold_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(foothold_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(foothold_robot
  PUBLIC Eigen3::Eigen absl::status absl::statusor
  PRIVATE foothold_text absl::strings nlohmann_json::nlohmann_json ${urdfdom_LIBRARIES}
          ${FOOTHOLD_TINYXML_LIBRARY} ${FOOTHOLD_CONSOLE_BRIDGE_LIBRARY})
foothold_strict(foothold_robot)
