-- 003_ignition_time: when the fire was lit ([fire] ignition_s in experiment.toml, docs/formats.md).
--
-- Analyses line experiments up on the time since ignition (docs/cli.md, "Analysis"). NULL means the
-- bundle did not say: the record's first sample stands for it, which is what every experiment
-- stored before this migration gets.

ALTER TABLE experiments ADD COLUMN fire_ignition_s REAL;
