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
// A stub of a command that display lists compile (GL 1.5 § 5.4) is compiled too, so that
// the list keeps its place and the gap is reported when the list executes: true when the
// call was recorded into the list being compiled (the stub then returns).
bool compile_unimplemented(const char* gl_name);
}
