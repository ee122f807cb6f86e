# core/geometry: being written.
