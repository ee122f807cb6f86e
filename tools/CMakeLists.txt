# tools/: development tools for the recovery map, not shipped and not run by ctest; their
# output is what docs/recovery.md and docs/executable-plans.md quote. Each prints --help.
find_package(CLI11 CONFIG REQUIRED)
add_library(foothold_tool_inputs STATIC recovery/tool_inputs.cc)
foothold_include_own_folder(foothold_tool_inputs)
target_link_libraries(foothold_tool_inputs
  PUBLIC foothold::pim foothold::robot foothold::geometry CLI11::CLI11 absl::statusor
  PRIVATE absl::strings)
foothold_strict(foothold_tool_inputs)

# recovery_tool(<name> <source>): one tool on the robots and grounds of deploy/.
function(recovery_tool name source)
  add_executable(${name} recovery/${source})
  target_link_libraries(${name} PRIVATE foothold_tool_inputs)
  foothold_strict(${name})
endfunction()

recovery_tool(recovery_experiments experiments.cc)  # the thesis's 4.4 experiments, one map per ground
target_link_libraries(recovery_experiments PRIVATE foothold::sim)  # --replay: plans in MuJoCo
recovery_tool(recovery_probe probe.cc)              # map connectivity, supine reachability
recovery_tool(recovery_mask_completeness mask_completeness.cc)  # masked against rebuilt maps
recovery_tool(recovery_supine_flood supine_flood.cc)  # flood fill from sitting, foot and hand down
recovery_tool(recovery_pose pose.cc)                # a named fallen pose, contact by contact
