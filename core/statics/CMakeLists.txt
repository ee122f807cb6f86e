# core/statics: not built yet.
