# tests/cli: none yet.
