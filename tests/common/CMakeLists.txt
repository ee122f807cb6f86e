# tests/common: the header-only helpers of core/common.
foothold_test(common_test SOURCES quote_test.cc LIBS absl::status)
target_include_directories(common_test PRIVATE ${PROJECT_SOURCE_DIR})
