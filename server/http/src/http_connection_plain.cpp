// HttpConnection over plain TCP, instantiated here (http_connection_impl.h says why).
#include "http_connection_impl.h"

namespace ts::http::internal {

template class HttpConnection<beast::tcp_stream>;

}  // namespace ts::http::internal
