# sim/: replay of recovery plans in MuJoCo. Outside core/ on purpose: core stays free of the
# simulator. The daemon links it (the Simulate RPC); the CLI asks the daemon.
add_library(foothold_sim
  mjcf.cc
  mujoco_guard.cc
  mujoco_model.cc
  schedule.cc
  contact_watch.cc
  replay_input.cc
  step_size.cc
  replayer.cc
  replay.cc)
add_library(foothold::sim ALIAS foothold_sim)
target_include_directories(foothold_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_sim
  PUBLIC foothold::robot foothold::geometry foothold::kinematics foothold::pim mujoco::mujoco
         Eigen3::Eigen absl::status absl::statusor absl::function_ref
  PRIVATE foothold_text absl::strings absl::str_format)
foothold_strict(foothold_sim)
