# ts::base: Status and Result<T>, checkpoints and byte-width text padding (ts/text_pad.h), shared by
# every library (header-only, no dependencies).
add_library(ts_base INTERFACE)
add_library(ts::base ALIAS ts_base)
target_include_directories(ts_base INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(ts_base INTERFACE cxx_std_20)
