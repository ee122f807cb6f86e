# tests/statics: none yet.
