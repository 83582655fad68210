// Internal: the OpenGL 3.3 core API. Debian has no glad; Mesa's libGL (through GLVND) exports
// every core entry point, so the prototypes are declared directly.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

#include <string>

namespace ts::render::gl {

// "" when no GL error is pending, else the names of the pending errors (which are cleared).
std::string TakeGlErrors();

}  // namespace ts::render::gl
