# tests/common: the helpers of core/common (the termination condition).
foothold_test(common_test SOURCES termination_test.cc LIBS foothold::common)
