# tests/common: the helpers of core/common.
foothold_test(common_test SOURCES quote_test.cc json_text_test.cc termination_test.cc
              LIBS foothold::common absl::status absl::statusor nlohmann_json::nlohmann_json)
target_include_directories(common_test PRIVATE ${PROJECT_SOURCE_DIR})
