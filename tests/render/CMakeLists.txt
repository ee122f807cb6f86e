# tests/render: the SVG/HTML writers of the CLI (client/render), checked with a real XML parser.
find_package(LibXml2 REQUIRED)
add_library(foothold_test_xml STATIC xml_check.cc)
target_include_directories(foothold_test_xml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foothold_test_xml PUBLIC LibXml2::LibXml2)
foothold_strict(foothold_test_xml)

foothold_test(render_test SOURCES render_test.cc LIBS foothold_render foothold_test_xml)

# The pictures end to end: the real CLI against a real footholdd.
if(TARGET footholdd)
  # It starts from the database with the recovery map the CLI tests share (tests/CMakeLists.txt).
  foothold_test(render_cli_test SOURCES render_cli_test.cc LIBS foothold_test_cli foothold_test_xml
                NO_DISCOVER)
  gtest_discover_tests(render_cli_test DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS render_cli_test FIXTURES_REQUIRED recovery_cli_seed
               ENVIRONMENT "${FOOTHOLD_RECOVERY_SEED_ENV}")
endif()
