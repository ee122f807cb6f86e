# storage/: the SQLite store (schema, migrations, atomic map publish). Knows SQLite, not gRPC.
add_library(foothold_storage STATIC
  artifact.cc
  map_spec.cc
  reserve.cc
  schema.cc
  sha256.cc
  sqlite.cc
  store.cc
  store_import.cc
  store_read_only.cc)
add_library(foothold::storage ALIAS foothold_storage)
target_include_directories(foothold_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_storage
  PUBLIC absl::status absl::statusor
  PRIVATE foothold_text SQLite::SQLite3 OpenSSL::Crypto absl::strings nlohmann_json::nlohmann_json)
foothold_strict(foothold_storage)
