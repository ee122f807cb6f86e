# tests/kstep: none yet.
