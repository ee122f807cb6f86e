# core/kinematics: forward kinematics, contact Jacobians, centre of mass, gravity vector, and
# the robot's named points.
foothold_library(foothold_kinematics
  SOURCES kinematics.cc named_points.cc
  PUBLIC foothold::robot Eigen3::Eigen)
