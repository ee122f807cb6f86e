# core/pim: the global pseudo-inverse map and the recovery planner (thesis chapters 3 and 4).
add_library(foothold_pim
  contact_state.cc
  torque_need.cc
  roadmap.cc
  sampling.cc)
add_library(foothold::pim ALIAS foothold_pim)
target_include_directories(foothold_pim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_pim
  PUBLIC foothold::geometry foothold::robot Eigen3::Eigen absl::status absl::statusor
  PRIVATE absl::strings)
foothold_strict(foothold_pim)
