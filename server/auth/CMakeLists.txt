# ts::auth: roles, the token file and which role each request needs. Pure, no sockets.
add_library(ts_auth
  src/role.cpp
  src/token_table.cpp
  src/access.cpp
)
add_library(ts::auth ALIAS ts_auth)
target_include_directories(ts_auth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_auth PUBLIC ts::base PRIVATE fmt::fmt ts_warnings)
target_compile_features(ts_auth PUBLIC cxx_std_20)
