# core/common: small header-only helpers every core module may use (byte order, cancellation,
# bounded quoting of user text, JSON text positions).
foothold_library(foothold_common INTERFACE
  PUBLIC absl::status absl::statusor absl::strings nlohmann_json::nlohmann_json)
