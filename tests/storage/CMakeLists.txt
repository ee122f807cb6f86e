# tests/storage: the store on real SQLite files in temp dirs, and a daemon killed mid-build.
foothold_test(storage_test SOURCES store_test.cc LIBS foothold_storage SQLite::SQLite3)
if(TARGET footholdd)
  foothold_test(storage_crash_test SOURCES crash_test.cc
                LIBS foothold_storage foothold_client foothold_test_process)
endif()
