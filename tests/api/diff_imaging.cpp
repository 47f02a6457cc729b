// Differential sequence for GL_ARB_imaging's commands and enums (GL 1.5 § 3.6.3) as
// Mesa 22.3 answers them: every command, outside glBegin/glEnd, inside, and while a
// display list is compiled; what the queries write; the capabilities and glGet names
// of the subset; GL_EXTENSIONS. Compiled twice like the other diff_*.cpp files.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include "api_log.hpp"
#include "diff_util.hpp"

#include <cstring>
#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

namespace {

GLfloat fbuf[64];
GLint ibuf[64];
GLubyte bytes[4096];

void reset_buffers() {
  for (GLfloat& f : fbuf) f = kFloatSentinel;
  for (GLint& i : ibuf) i = kIntSentinel;
  std::memset(bytes, 0xA5, sizeof bytes);
}

struct ImagingCall {
  const char* name;
  void (*call)();
};

// Valid-looking arguments: a well-formed call of each command.
const ImagingCall kCalls[] = {
    {"glColorTable", [] { glColorTable(GL_COLOR_TABLE, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glColorTableParameterfv", [] { glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, fbuf); }},
    {"glColorTableParameteriv", [] { glColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, ibuf); }},
    {"glCopyColorTable", [] { glCopyColorTable(GL_COLOR_TABLE, GL_RGBA, 0, 0, 4); }},
    {"glGetColorTable", [] { glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glGetColorTableParameterfv", [] { glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, fbuf); }},
    {"glGetColorTableParameteriv", [] { glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, ibuf); }},
    {"glColorSubTable", [] { glColorSubTable(GL_COLOR_TABLE, 0, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glCopyColorSubTable", [] { glCopyColorSubTable(GL_COLOR_TABLE, 0, 0, 0, 2); }},
    {"glConvolutionFilter1D", [] { glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 3, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glConvolutionFilter2D",
     [] { glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glConvolutionParameterf", [] { glConvolutionParameterf(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE); }},
    {"glConvolutionParameterfv", [] { glConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, fbuf); }},
    {"glConvolutionParameteri", [] { glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE); }},
    {"glConvolutionParameteriv", [] { glConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_BIAS, ibuf); }},
    {"glCopyConvolutionFilter1D", [] { glCopyConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 0, 0, 3); }},
    {"glCopyConvolutionFilter2D", [] { glCopyConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 0, 0, 3, 3); }},
    {"glGetConvolutionFilter", [] { glGetConvolutionFilter(GL_CONVOLUTION_2D, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glGetConvolutionParameterfv",
     [] { glGetConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, fbuf); }},
    {"glGetConvolutionParameteriv",
     [] { glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_HEIGHT, ibuf); }},
    {"glGetSeparableFilter",
     [] { glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_UNSIGNED_BYTE, bytes, bytes + 64, bytes + 128); }},
    {"glSeparableFilter2D",
     [] { glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, bytes, bytes + 64); }},
    {"glGetHistogram", [] { glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glGetHistogramParameterfv", [] { glGetHistogramParameterfv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, fbuf); }},
    {"glGetHistogramParameteriv", [] { glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_SINK, ibuf); }},
    {"glGetMinmax", [] { glGetMinmax(GL_MINMAX, GL_FALSE, GL_RGBA, GL_FLOAT, fbuf); }},
    {"glGetMinmaxParameterfv", [] { glGetMinmaxParameterfv(GL_MINMAX, GL_MINMAX_FORMAT, fbuf); }},
    {"glGetMinmaxParameteriv", [] { glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_SINK, ibuf); }},
    {"glHistogram", [] { glHistogram(GL_HISTOGRAM, 256, GL_RGBA, GL_FALSE); }},
    {"glMinmax", [] { glMinmax(GL_MINMAX, GL_RGBA, GL_TRUE); }},
    {"glResetHistogram", [] { glResetHistogram(GL_HISTOGRAM); }},
    {"glResetMinmax", [] { glResetMinmax(GL_MINMAX); }},
    // Bad enums answer the same.
    {"glColorTable(bad target)", [] { glColorTable(GL_RGBA, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, bytes); }},
    {"glHistogram(bad width)", [] { glHistogram(GL_HISTOGRAM, -3, GL_RGBA, GL_FALSE); }},
    {"glGetMinmax(bad format)", [] { glGetMinmax(GL_MINMAX, GL_FALSE, 0, GL_FLOAT, fbuf); }},
};

const GLenum kCapabilities[] = {GL_COLOR_TABLE,    GL_POST_CONVOLUTION_COLOR_TABLE, GL_POST_COLOR_MATRIX_COLOR_TABLE,
                                GL_CONVOLUTION_1D, GL_CONVOLUTION_2D,             GL_SEPARABLE_2D,
                                GL_HISTOGRAM,      GL_MINMAX};

const GLenum kGetNames[] = {GL_COLOR_MATRIX, GL_COLOR_MATRIX_STACK_DEPTH, GL_MAX_COLOR_MATRIX_STACK_DEPTH,
                            GL_POST_COLOR_MATRIX_RED_SCALE, GL_POST_COLOR_MATRIX_ALPHA_BIAS,
                            GL_POST_CONVOLUTION_RED_SCALE, GL_POST_CONVOLUTION_GREEN_BIAS,
                            GL_MAX_CONVOLUTION_WIDTH, GL_MAX_CONVOLUTION_HEIGHT};

}  // namespace

void imaging_commands(Env& env) {
  Log& log = env.log;
  err(log, "initial");
  for (const ImagingCall& c : kCalls) {
    reset_buffers();
    c.call();
    err(log, std::string(c.name) + " error");
    log.floats(std::string(c.name) + " float output", fbuf, 4);
    log.integers(std::string(c.name) + " integer output", ibuf, 4);
    log.bytes(std::string(c.name) + " byte output", bytes, 16);
  }
  // Compiled: nothing enters the list, the error is immediate.
  const GLuint list = glGenLists(1);
  for (const ImagingCall& c : kCalls) {
    glNewList(list, GL_COMPILE);
    c.call();
    err(log, std::string(c.name) + " while compiling");
    glEndList();
    glCallList(list);
    err(log, std::string(c.name) + " list called");
  }
  glDeleteLists(list, 1);
  for (const ImagingCall& c : kCalls) {
    glBegin(GL_POINTS);
    c.call();
    err(log, std::string(c.name) + " inside glBegin");
    glEnd();
    err(log, std::string(c.name) + " glEnd");
  }
  for (GLenum cap : kCapabilities) {
    glEnable(cap);
    err(log, "glEnable(" + hex(cap) + ")");
    log.integer("glIsEnabled(" + hex(cap) + ")", glIsEnabled(cap));
    err(log, "glIsEnabled(" + hex(cap) + ") error");
    glDisable(cap);
    err(log, "glDisable(" + hex(cap) + ")");
  }
  for (GLenum name : kGetNames) query_all(log, StateVar{hex(name).c_str(), name, 1});
  const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  log.flag("GL_ARB_imaging in GL_EXTENSIONS", ext && std::strstr(ext, "GL_ARB_imaging") != nullptr);
  // glBlendColor and glBlendEquation, the subset's part that GL 1.4 made core, work.
  glBlendColor(0.25f, 0.5f, 0.75f, 1.0f);
  glBlendEquation(GL_FUNC_SUBTRACT);
  err(log, "glBlendColor, glBlendEquation");
  query_all(log, StateVar{"GL_BLEND_COLOR", GL_BLEND_COLOR, 4});
  query_all(log, StateVar{"GL_BLEND_EQUATION", GL_BLEND_EQUATION, 1});
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
