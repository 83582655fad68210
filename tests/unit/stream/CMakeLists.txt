ts_add_test_binary(ts_stream_tests LABEL unit
  SOURCES scene_spec_test.cpp playback_clock_test.cpp scheduler_test.cpp frame_cache_test.cpp
          keyframe_wire_test.cpp session_hub_test.cpp ticker_test.cpp push_order_test.cpp
  LIBS ts::stream ts::service ts::store ts::import ts::core ts::proto ts_test_support)
