// The texts of GLU's numbered NURBS and tessellator errors (gluErrorString), shared by
// the objects that report them.
#pragma once

namespace mgl::glu {

// n = 1..37 for GLU_NURBS_ERROR1..37, 1..6 for GLU_TESS_ERROR1..6.
const char* nurbs_error_string(int n);
const char* tess_error_string(int n);

}  // namespace mgl::glu
