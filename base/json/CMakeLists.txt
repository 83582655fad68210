# ts::json: JSON for every part (the importers, the CLI, the viewer) through the one JSON library,
# nlohmann-json: documents, and strict parsing whose errors are Status values naming the file, the
# line and the column. Needs nothing of tunnelsight but ts::base, so the viewer links it too.
add_library(ts_json STATIC src/json_document.cpp src/json_parse.cpp)
add_library(ts::json ALIAS ts_json)
target_include_directories(ts_json PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_json PUBLIC ts::base nlohmann_json::nlohmann_json PRIVATE ts_warnings)
target_compile_features(ts_json PUBLIC cxx_std_20)
