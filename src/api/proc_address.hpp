// Entry-point lookup by GL name, from the table tools/gen/gen_gl.py generates.
#pragma once

namespace mgl::api {
void (*lookup_proc(const char* name))();
}
