# core/ik: damped least-squares IK on contact targets, singular candidates, body-vs-surface check.
add_library(foothold_ik ik.cc penetration.cc singular.cc)
add_library(foothold::ik ALIAS foothold_ik)
target_include_directories(foothold_ik PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_ik
  PUBLIC foothold::common foothold::kinematics foothold::geometry Eigen3::Eigen
  PRIVATE absl::strings absl::str_format)
foothold_strict(foothold_ik)
