# tests/storage: the store on real SQLite files in temp dirs.
foothold_test(storage_test SOURCES store_test.cc LIBS foothold_storage SQLite::SQLite3)
