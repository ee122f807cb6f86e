# text/: header-only helpers for text that people write or read, shared by the core, the
# server and the client (which links no core library): bounded quoting of user text, JSON
# parsing that says where it failed, XML escaping, strict number parsing. Needs only Abseil's
# status types and nlohmann-json.
add_library(foothold_text INTERFACE)
add_library(foothold::text ALIAS foothold_text)
target_include_directories(foothold_text INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_text INTERFACE absl::status absl::statusor
                                              nlohmann_json::nlohmann_json)
