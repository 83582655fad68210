# db: the database's definition. Numbered migrations (NNN_name.sql, applied in number order by the
# store), embedded at build time as ts::db_sql::Files(). No C++ logic of its own.
ts_embed_files(TARGET ts_db_sql NAMESPACE ts::db_sql HEADER db_sql.h
  FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/migrations/001_initial.sql
    ${CMAKE_CURRENT_SOURCE_DIR}/migrations/002_series_checksums.sql
    ${CMAKE_CURRENT_SOURCE_DIR}/migrations/003_ignition_time.sql
    ${CMAKE_CURRENT_SOURCE_DIR}/migrations/004_live_rows.sql
)
