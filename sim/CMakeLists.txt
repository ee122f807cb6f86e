# sim/: replay of recovery plans in MuJoCo. Outside core/ on purpose: core stays free of the
# simulator. The daemon links it (the Simulate RPC); the CLI asks the daemon.
foothold_library(foothold_sim
  SOURCES mjcf.cc mujoco_guard.cc mujoco_model.cc schedule.cc contact_watch.cc replay_input.cc
          step_size.cc replayer.cc replay.cc
  PUBLIC foothold::robot foothold::geometry foothold::kinematics foothold::pim mujoco::mujoco
         Eigen3::Eigen absl::status absl::statusor absl::function_ref
  PRIVATE foothold::text absl::strings absl::str_format)
