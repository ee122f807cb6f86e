# The MuJoCo replay, on the real engine.
foothold_test(sim_tests SOURCES mjcf_test.cc schedule_test.cc contact_watch_test.cc replay_test.cc curved_replay_test.cc guard_test.cc step_size_test.cc LIBS foothold::sim foothold::pim)
target_compile_definitions(sim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
