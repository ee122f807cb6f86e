# tests/ik: none yet.
