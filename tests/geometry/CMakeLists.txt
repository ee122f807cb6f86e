# tests/geometry: none yet.
