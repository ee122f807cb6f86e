# server/: footholdd, the daemon (gRPC callback API, map cache, build pool, signals, config).
if(NOT TARGET foothold::kstep)
  message(STATUS "server: core/kstep is not built yet; footholdd skipped")
  return()
endif()
add_library(foothold_server STATIC
  artifacts_service.cc
  map_artifact.cc
  auth.cc
  build_job.cc
  build_watch_reactor.cc
  config.cc
  daemon.cc
  db_lock.cc
  default_deploy_dir.cc
  kstep_gravity_kind.cc
  memory_upkeep.cc
  kstep_kind.cc
  kstep_shared.cc
  map_cache.cc
  map_growth.cc
  map_kinds.cc
  map_manager.cc
  maps_service.cc
  metrics.cc
  plan_pool.cc
  planner_service.cc
  records.cc
  recovery_kind.cc
  recovery_plan.cc
  recovery_points.cc
  registry_service.cc
  robots.cc
  simulate.cc
  undecodable.cc
  validate.cc)
foothold_include_own_folder(foothold_server)
target_link_libraries(foothold_server
  PUBLIC foothold_proto foothold::text foothold_storage foothold::geometry foothold::kstep foothold::kstep_gravity foothold::pim
         foothold::robot foothold::kinematics foothold::sim
         gRPC::grpc++ gRPC::grpc++_reflection spdlog::spdlog Boost::headers Threads::Threads
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json prometheus-cpp::pull prometheus-cpp::core)
# Boost.Asio headers only; no separately built Boost.System needed.
target_compile_definitions(foothold_server PUBLIC BOOST_ASIO_NO_DEPRECATED)
foothold_strict(foothold_server)

add_executable(footholdd main.cc)
target_link_libraries(footholdd PRIVATE foothold_server)
foothold_strict(footholdd)
install(TARGETS footholdd RUNTIME DESTINATION bin)
# The default robots and surfaces, where DefaultDeployDir() looks (bin/../share/foothold): a
# link to deploy/ in the build tree, a copy when installed.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share")
file(CREATE_LINK "${FOOTHOLD_ROOT}/deploy" "${CMAKE_BINARY_DIR}/share/foothold" SYMBOLIC)
install(DIRECTORY "${FOOTHOLD_ROOT}/deploy/robots" "${FOOTHOLD_ROOT}/deploy/surfaces"
        DESTINATION share/foothold)
