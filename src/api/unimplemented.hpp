// Shared by the hand-written entry points (src/api/*.cpp) and the generated stubs.
//
// MGLAPI marks a definition of an exported GL entry point. tools/gen/gen_gl.py scans
// src/api for lines that start with it: every GL 1.5 command without such a definition
// gets a generated stub that calls unimplemented(), so the full API links while the
// gaps stay visible (GL_INVALID_OPERATION, and a message under MINIGL_DEBUG).
#pragma once

#include <GL/gl.h>

#define MGLAPI extern "C" MGL_EXPORT

namespace mgl::api {
void unimplemented(const char* gl_name);
}
