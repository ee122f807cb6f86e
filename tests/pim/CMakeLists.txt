# tests/pim: none yet.
