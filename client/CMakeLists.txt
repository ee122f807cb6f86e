# client/: not built yet.
