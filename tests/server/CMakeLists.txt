# tests/server: none yet.
