# core/ik: not built yet.
