# core/common: small header-only helpers every core module may use (byte order, stopping long
# computations), with text/'s helpers for what people write.
foothold_library(foothold_common INTERFACE
  PUBLIC foothold::text absl::status absl::statusor absl::strings)
