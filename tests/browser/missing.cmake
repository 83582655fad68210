# The browser test where CMake found no node or npm: it fails, and says what to install.
message(FATAL_ERROR "browser test: FAILED: ${WHAT} not found when CMake configured; install node (>= 20) and npm, "
                    "then reconfigure (tests/browser/CMakeLists.txt, docs/web.md)")
