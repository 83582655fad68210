// What the fuzz targets share (tests/fuzz, docs/fuzzing.md): a scratch directory per process,
// whole-file writes, the split of one fuzz input into several files, and the check that turns a
// broken promise into a crash libFuzzer records.
//
// Test code only, used by one fuzzing thread; every failure aborts the process, which is how a
// libFuzzer target reports (the input that did it is saved as a crash artifact).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ts::fuzz {

// Aborts with `what` on stderr when `ok` is false: a promise of the code under test was broken.
void Require(bool ok, std::string_view what);

// For a target whose server has threads: when $TS_FUZZ_STALL_DUMP names a file, writes every
// thread's stack (gdb attached to this process) there, so that a request left unanswered can be
// traced to what the server was doing. Does nothing otherwise.
void DumpThreadsIfAsked(std::string_view why);

// A fresh directory under $TMPDIR (or /tmp) for this process, removed at exit. Made on first use.
const std::filesystem::path& ScratchDir();

// Replaces `file` with `bytes`; aborts when that fails (the machine, not the code under test).
void WriteFile(const std::filesystem::path& file, std::string_view bytes);
// The bytes of `file`; aborts when it cannot be read (the seed files are part of the checkout).
std::string ReadFile(const std::filesystem::path& file);

// `data` cut at every NUL byte, at most `max_parts` parts (the last one keeps any further NULs):
// how a target that reads several files takes them all from one input.
std::vector<std::string_view> SplitParts(const std::uint8_t* data, std::size_t size, std::size_t max_parts);

}  // namespace ts::fuzz
