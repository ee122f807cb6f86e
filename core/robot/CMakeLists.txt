# core/robot: not built yet.
