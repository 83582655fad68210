// The one way server/http includes Boost.Beast: after ts/net/asio.h (which puts <utility> before
// Asio, for Boost 1.74 under GCC 12's C++20).
#pragma once

// clang-format off
#include "ts/net/asio.h"
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
// clang-format on
