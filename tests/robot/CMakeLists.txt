# tests/robot: none yet.
