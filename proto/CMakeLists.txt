# proto/: not built yet.
