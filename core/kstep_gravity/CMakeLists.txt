# core/kstep_gravity: the K-step map under gravity (thesis 5.6), sharing core/kstep's geometry.
foothold_library(foothold_kstep_gravity
  SOURCES assignment.cc ballistic.cc departure_index.cc flight.cc map.cc plan_query.cc
          polynomial.cc serialization.cc trajectories.cc
  PUBLIC foothold::kstep foothold::geometry absl::status absl::statusor absl::str_format
         absl::strings Eigen3::Eigen
  PRIVATE foothold::common)
