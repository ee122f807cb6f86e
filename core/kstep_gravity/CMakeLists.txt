# core/kstep_gravity: the K-step map under gravity (thesis 5.6), sharing core/kstep's geometry.
add_library(foothold_kstep_gravity
  assignment.cc
  ballistic.cc
  departure_index.cc
  flight.cc
  map.cc
  plan_query.cc
  polynomial.cc
  serialization.cc
  trajectories.cc
)
add_library(foothold::kstep_gravity ALIAS foothold_kstep_gravity)
target_include_directories(foothold_kstep_gravity PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_kstep_gravity PUBLIC foothold::kstep foothold::geometry absl::status
                                                    absl::statusor absl::str_format absl::strings
                                                    Eigen3::Eigen)
foothold_strict(foothold_kstep_gravity)
