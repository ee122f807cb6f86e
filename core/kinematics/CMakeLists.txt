# core/kinematics: not built yet.
