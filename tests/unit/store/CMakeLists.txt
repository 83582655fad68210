ts_add_test_binary(store_tests LABEL unit
  SOURCES
    store_test_support.cpp
    open_test.cpp
    import_load_test.cpp
    replace_test.cpp
    import_failure_test.cpp
    import_from_test.cpp
    list_delete_test.cpp
    concurrency_test.cpp
    store_faults_test.cpp
    live_test.cpp
    backup_test.cpp
    restore_test.cpp
    migration_backup_test.cpp
  LIBS ts::store ts::import ts_test_support SQLite::SQLite3 fmt::fmt)
