# storage/: the SQLite store (schema, migrations, atomic map publish). Knows SQLite, not gRPC.
foothold_library(foothold_storage
  SOURCES artifact.cc map_rows.cc map_spec.cc reserve.cc schema.cc sha256.cc sqlite.cc store.cc
          store_import.cc store_read_only.cc store_versions.cc
  PUBLIC absl::status absl::statusor
  PRIVATE foothold::text SQLite::SQLite3 OpenSSL::Crypto absl::strings
          nlohmann_json::nlohmann_json)
