# text/: header-only helpers for text that people write or read, shared by the core, the
# server and the client (which links no core library): bounded quoting of user text, JSON
# parsing that says where it failed, XML escaping, strict number parsing. Needs only Abseil's
# status types and nlohmann-json.
foothold_library(foothold_text INTERFACE
  PUBLIC absl::status absl::statusor absl::strings nlohmann_json::nlohmann_json)
