// The same program as C++: the compat headers' declarations are extern "C", so the
// calls link to the C exports.
#include "glext_names.c"
