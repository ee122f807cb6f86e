# client/: libfoothold-client (foothold::client) over the generated stubs, and the `foothold`
# CLI on top. Installed with a CMake package so other projects can find_package(foothold).
add_library(foothold_client STATIC client.cc)
add_library(foothold::client ALIAS foothold_client)
set_target_properties(foothold_client PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME client
                                                 OUTPUT_NAME foothold-client)
target_include_directories(foothold_client PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(foothold_client PUBLIC foothold_proto gRPC::grpc++ absl::status absl::statusor)
foothold_strict(foothold_client)

# Pictures of plans and maps (SVG, self-contained HTML), from the proto messages alone.
add_library(foothold_render STATIC
  render/html_page.cc
  render/kstep_figure.cc
  render/kstep_gravity_figure.cc
  render/kstep_player.cc
  render/recovery_figure.cc
  render/recovery_map_figure.cc
  render/recovery_player.cc
  render/stick_figure.cc
  render/surface_shape.cc
  render/svg.cc)
foothold_include_own_folder(foothold_render)
target_link_libraries(foothold_render PUBLIC foothold_proto foothold::text absl::status
                                             absl::statusor)
foothold_strict(foothold_render)

# What the CLI parses from people (arguments, files, batch lines): a library of its own so that
# the fuzzers (tests/fuzz) run the same code. The helpers it shares with the server and the core
# are text/'s headers: nothing of the core is linked.
add_library(foothold_cli_parsers STATIC
  cli/args.cc
  cli/batch_line.cc
  cli/command_line.cc
  cli/recovery_query.cc
  cli/text.cc)
target_include_directories(foothold_cli_parsers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(foothold_cli_parsers PUBLIC foothold_proto foothold::text PRIVATE CLI11::CLI11)
foothold_strict(foothold_cli_parsers)

add_executable(foothold
  cli/artifact_commands.cc
  cli/batch.cc
  cli/commands.cc
  cli/gravity_commands.cc
  cli/gravity_output.cc
  cli/main.cc
  cli/output.cc
  cli/output_file.cc
  cli/pictures.cc
  cli/progress.cc
  cli/recovery_commands.cc
  cli/recovery_output.cc
  cli/simulation.cc)
target_link_libraries(foothold PRIVATE foothold_cli_parsers foothold_client foothold_render
                                       nlohmann_json::nlohmann_json Threads::Threads)
foothold_strict(foothold)

# Package: headers, libraries, CLI, and footholdConfig.cmake.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS foothold_client EXPORT footholdTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS foothold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT footholdTargets NAMESPACE foothold:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foothold)
configure_package_config_file(footholdConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/footholdConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foothold)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/footholdConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/footholdConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/footholdConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foothold)
