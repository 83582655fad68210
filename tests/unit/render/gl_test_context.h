// A real OpenGL 3.3 core context for the render tests: a hidden GLFW window, made once per test
// binary and current on the main thread. Without an X display the tests fail with a message that
// says how to provide one (CI starts Xvfb).
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "ts/render/renderer.h"

namespace ts::render::testing {

// The shared renderer, or null when no context could be made; `error` then says why.
Renderer* SharedRenderer(std::string* error);

// Fixture for tests that draw: fails each test when there is no context.
class GlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    renderer_ = SharedRenderer(&error);
    if (renderer_ == nullptr) FAIL() << error;
  }
  Renderer& renderer() { return *renderer_; }

 private:
  Renderer* renderer_ = nullptr;
};

}  // namespace ts::render::testing
