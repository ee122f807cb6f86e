# server/: not built yet.
