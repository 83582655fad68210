-- 004_live_rows: live experiments (docs/store.md, "Live experiments").
--
-- A live experiment is stored as any other (its row, ranges, derivation, sensors and signals, with
-- empty series) and marked live; its rows arrive in appends and are kept one table row each, so an
-- append inserts and never rewrites what is stored. A row holds every column of its table in the
-- experiment's order (the sensors for readings, the signal names for signals), NaN where missing.
-- Closing turns the rows into the ordinary series blobs (in one transaction) and deletes them.

ALTER TABLE experiments ADD COLUMN live INTEGER NOT NULL DEFAULT 0 CHECK (live IN (0, 1));
ALTER TABLE experiments ADD COLUMN live_late_window_s REAL;

CREATE TABLE live_rows (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  table_kind    INTEGER NOT NULL CHECK (table_kind IN (0, 1)),  -- 0: readings, 1: signals
  time_s        REAL    NOT NULL,
  column_count  INTEGER NOT NULL CHECK (column_count >= 0),
  "values"      BLOB    NOT NULL CHECK (typeof("values") = 'blob' AND length("values") = 4 * column_count),
  values_crc32  INTEGER NOT NULL,
  PRIMARY KEY (experiment_id, table_kind, time_s)
);
