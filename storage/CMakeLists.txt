# storage/: not built yet.
