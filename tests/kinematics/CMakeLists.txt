# tests/kinematics: none yet.
