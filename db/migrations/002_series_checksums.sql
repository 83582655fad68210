-- 002_series_checksums: a CRC-32 beside every series blob (docs/store.md, "Checksums").
--
-- SQLite keeps no checksums of data: a byte overwritten inside the file would be read back as a
-- plausible number. The store computes the CRC-32 of each blob when it writes it and compares it
-- when it reads it; a mismatch is an error naming the experiment and sensor, never a value.
-- Rows stored before this migration get the checksum of the blob as it is now (ts_crc32 is a
-- function the store registers on its connection), so damage from here on is caught; NULL means
-- "never checked" and is accepted, but no version of the store writes it.

ALTER TABLE timebases ADD COLUMN times_crc32 INTEGER;
ALTER TABLE sensors ADD COLUMN values_crc32 INTEGER;
ALTER TABLE signals ADD COLUMN values_crc32 INTEGER;

UPDATE timebases SET times_crc32 = ts_crc32(times);
UPDATE sensors SET values_crc32 = ts_crc32("values");
UPDATE signals SET values_crc32 = ts_crc32("values");
