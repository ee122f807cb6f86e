# One Google Benchmark target per planner / subsystem; each part lives in its own .cmake file.
foreach(part geometry kstep physics pim service recovery_service sim)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake OPTIONAL)
endforeach()
