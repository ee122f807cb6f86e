# core/ik: damped least-squares IK on contact targets, singular candidates, body-vs-surface check.
foothold_library(foothold_ik
  SOURCES ik.cc penetration.cc singular.cc
  PUBLIC foothold::kinematics foothold::geometry foothold::common Eigen3::Eigen
  PRIVATE absl::strings absl::str_format)
