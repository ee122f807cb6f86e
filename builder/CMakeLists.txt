# builder/: foothold-build, a map build in one process without a daemon, written as a map
# artifact (batch jobs, CI, a Kubernetes Job); the same build code as footholdd.
if(NOT TARGET foothold_server)
  return()
endif()
add_executable(foothold-build main.cc build_args.cc)
foothold_include_own_folder(foothold-build)
target_link_libraries(foothold-build PRIVATE foothold_server CLI11::CLI11 nlohmann_json::nlohmann_json)
foothold_strict(foothold-build)
install(TARGETS foothold-build RUNTIME DESTINATION bin)
