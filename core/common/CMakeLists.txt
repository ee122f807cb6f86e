# core/common: small helpers every core module may use (termination, quoting, byte I/O).
add_library(foothold_common termination.cc)
add_library(foothold::common ALIAS foothold_common)
target_include_directories(foothold_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_common PUBLIC absl::status)
foothold_strict(foothold_common)
