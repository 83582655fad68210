# ts::stream: scenes, playback and shared sessions on top of the service. Scene spec checking, the
# shared frame cache (computed once, encoded once per encoding, bounded by bytes), the playback
# clock and the keyframe scheduler (pure), the session hub, clock sync and the per-connection
# handler that net sessions run (everything else goes on to the service).
add_library(ts_stream
  src/convert.cpp
  src/frame_cache.cpp
  src/keyframe_wire.cpp
  src/playback_clock.cpp
  src/scene_spec.cpp
  src/scheduler.cpp
  src/session_hub.cpp
  src/stream_connection.cpp
  src/scene_requests.cpp
  src/session_membership.cpp
  src/keyframe_push.cpp
  src/stream_server.cpp
  src/ticker.cpp
)
add_library(ts::stream ALIAS ts_stream)
target_include_directories(ts_stream PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_stream
  PUBLIC ts::service ts::net ts::core ts::proto ts::auth ts::work Threads::Threads
  PRIVATE fmt::fmt ts_warnings)
target_compile_features(ts_stream PUBLIC cxx_std_20)
