// The donor of the test binaries' precompiled headers (tests/CMakeLists.txt): compiled only so that
// CMake builds the headers once for every test binary to reuse.
