# tests/cli: the real `foothold` binary end to end against a real footholdd.
if(NOT TARGET footholdd)
  return()
endif()
foothold_test(cli_test SOURCES cli_test.cc LIBS foothold_test_process nlohmann_json::nlohmann_json)
