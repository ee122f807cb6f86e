# core/pim: not built yet.
