# core/kinematics: forward kinematics, contact Jacobians, centre of mass, gravity vector, and
# the robot's named points.
add_library(foothold_kinematics kinematics.cc named_points.cc)
add_library(foothold::kinematics ALIAS foothold_kinematics)
target_include_directories(foothold_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_kinematics PUBLIC foothold::robot Eigen3::Eigen)
foothold_strict(foothold_kinematics)
