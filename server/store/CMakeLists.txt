# ts::store: the SQLite experiment store. Opens and migrates the database (migrations embedded from
# db/; an older schema is backed up first), imports an experiment in one transaction, lists, loads
# and deletes; backs a database up while it is served, and restores one (ts/store/backup.h).
add_library(ts_store
  src/sqlite.cpp
  src/series_blob.cpp
  src/migrate.cpp
  src/write_experiment.cpp
  src/row_digest.cpp
  src/stream_import.cpp
  src/read_experiment.cpp
  src/live_rows.cpp
  src/side_files.cpp
  src/backup.cpp
  src/sqlite_experiment_store.cpp
)
add_library(ts::store ALIAS ts_store)
target_include_directories(ts_store
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_store PUBLIC ts::core PRIVATE ts_db_sql SQLite::SQLite3 ts_warnings)
target_compile_features(ts_store PUBLIC cxx_std_20)
