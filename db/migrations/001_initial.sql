-- 001_initial: the first schema of the tunnelsight experiment store (docs/store.md).
--
-- One row per experiment, its metadata in columns that can be queried. One row per sensor and per
-- signal, each holding its whole series as blobs, never a row per sample: times as little-endian
-- float64, values as little-endian float32, NaN kept for a missing sample. Series sampled at the same
-- instants share one row of `timebases`. Deleting an experiment deletes everything it owns (CASCADE;
-- the store turns foreign_keys on). The `schema_version` table is kept by the store's migration runner.

CREATE TABLE experiments (
  id                       INTEGER PRIMARY KEY,
  name                     TEXT    NOT NULL UNIQUE CHECK (length(name) > 0),
  title                    TEXT    NOT NULL,
  description              TEXT    NOT NULL,
  source                   TEXT    NOT NULL,
  scale                    TEXT    NOT NULL CHECK (scale IN ('full', 'model')),
  scale_factor             REAL    NOT NULL CHECK (scale_factor > 0),
  tunnel_length_m          REAL    NOT NULL CHECK (tunnel_length_m > 0),
  tunnel_width_m           REAL    NOT NULL CHECK (tunnel_width_m > 0),
  tunnel_height_m          REAL    NOT NULL CHECK (tunnel_height_m > 0),
  tunnel_cross_section     TEXT    NOT NULL,
  fire_x_m                 REAL    NOT NULL,
  fire_y_m                 REAL    NOT NULL,
  fire_z_m                 REAL    NOT NULL,
  fire_size_x_m            REAL    NOT NULL CHECK (fire_size_x_m >= 0),
  fire_size_y_m            REAL    NOT NULL CHECK (fire_size_y_m >= 0),
  fire_size_z_m            REAL    NOT NULL CHECK (fire_size_z_m >= 0),
  fire_peak_hrr_kw         REAL,   -- NULL: not given
  ventilation_kind         TEXT    NOT NULL
                           CHECK (ventilation_kind IN ('longitudinal', 'transverse', 'natural', 'none')),
  ventilation_velocity_m_s REAL,   -- NULL: not given; + means towards +x
  ventilation_direction    TEXT    NOT NULL CHECK (ventilation_direction IN ('+x', '-x')),
  fire_temperature_c       REAL    NOT NULL,
  visibility_factor        REAL    NOT NULL CHECK (visibility_factor > 0),
  max_visibility_m         REAL    NOT NULL CHECK (max_visibility_m > 0),
  imported_at              INTEGER NOT NULL,  -- unix seconds
  start_time_s             REAL    NOT NULL,  -- first sample time of any sensor (0 without samples)
  end_time_s               REAL    NOT NULL   -- last sample time of any sensor (0 without samples)
);

-- Display ranges for colour scales, e.g. temperature_c -> [0, 1000].
CREATE TABLE ranges (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  key           TEXT    NOT NULL CHECK (length(key) > 0),
  min           REAL    NOT NULL,
  max           REAL    NOT NULL,
  PRIMARY KEY (experiment_id, key)
);

-- Constants of the derivation correlations, e.g. ambient_temperature_c -> 20.
CREATE TABLE derivation (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  key           TEXT    NOT NULL CHECK (length(key) > 0),
  value         REAL    NOT NULL,
  PRIMARY KEY (experiment_id, key)
);

-- One time column, shared by every series of an experiment sampled at the same instants.
CREATE TABLE timebases (
  id            INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  sample_count  INTEGER NOT NULL CHECK (sample_count >= 0),
  times         BLOB    NOT NULL CHECK (typeof(times) = 'blob' AND length(times) = 8 * sample_count),
  -- The parent key of the series' (experiment_id, timebase_id): a series can only use a time column
  -- of its own experiment.
  UNIQUE (experiment_id, id)
);

-- Rows are inserted in the experiment's sensor order, so `id` order is that order.
CREATE TABLE sensors (
  id            INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  sensor_id     TEXT    NOT NULL CHECK (length(sensor_id) > 0),
  kind          TEXT    NOT NULL,  -- thermocouple, gas_analyser, ...
  quantity      TEXT    NOT NULL,  -- temperature, o2, co, ...
  unit          TEXT    NOT NULL,  -- the quantity's one unit: C, %, ppm, ...
  x_m           REAL    NOT NULL,
  y_m           REAL    NOT NULL,
  z_m           REAL    NOT NULL,
  sample_count  INTEGER NOT NULL CHECK (sample_count >= 0),
  timebase_id   INTEGER NOT NULL,
  "values"      BLOB    NOT NULL CHECK (typeof("values") = 'blob' AND length("values") = 4 * sample_count),
  UNIQUE (experiment_id, sensor_id),
  FOREIGN KEY (experiment_id, timebase_id) REFERENCES timebases (experiment_id, id) ON DELETE CASCADE
);
CREATE INDEX sensors_by_timebase ON sensors (experiment_id, timebase_id);

-- Quantities of the whole experiment (signals.csv), e.g. hrr_kw. Same layout as a sensor's series.
CREATE TABLE signals (
  id            INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  name          TEXT    NOT NULL CHECK (length(name) > 0),
  sample_count  INTEGER NOT NULL CHECK (sample_count >= 0),
  timebase_id   INTEGER NOT NULL,
  "values"      BLOB    NOT NULL CHECK (typeof("values") = 'blob' AND length("values") = 4 * sample_count),
  UNIQUE (experiment_id, name),
  FOREIGN KEY (experiment_id, timebase_id) REFERENCES timebases (experiment_id, id) ON DELETE CASCADE
);
CREATE INDEX signals_by_timebase ON signals (experiment_id, timebase_id);
