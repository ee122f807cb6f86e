# tests/storage: none yet.
