# core/kstep: not built yet.
