# core/common: small helpers every core module may use: one termination condition for long
# computations (deadline, cancel flag, predicate), byte order, and text/'s helpers.
foothold_library(foothold_common
  SOURCES termination.cc
  PUBLIC foothold::text absl::status absl::statusor absl::strings)
