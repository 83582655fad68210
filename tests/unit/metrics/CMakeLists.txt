# The metrics library: the request registry under threads, the Prometheus text byte for byte.
ts_add_test_binary(ts_metrics_tests LABEL unit
  SOURCES registry_test.cpp prometheus_test.cpp
  LIBS ts::metrics)

# The metrics of a real server on 127.0.0.1:0: ServerStatusReply's new fields and MetricsText.
ts_add_test_binary(metrics_server_tests LABEL integration
  SOURCES server_metrics_test.cpp
  LIBS ts_server_lib ts::client ts::import ts::store ts_test_support)
