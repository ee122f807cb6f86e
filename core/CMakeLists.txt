# core/: pure computation. No gRPC, no SQLite, no logging sinks (see DESIGN.md).
foreach(module common geometry kstep kstep_gravity robot kinematics statics ik pim)
  add_subdirectory(${module})
endforeach()
