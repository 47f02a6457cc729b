/*
 * The OSMesa off-screen rendering API on top of miniGL.
 *
 * A program written for Mesa's OSMesa compiles unchanged against this header: each
 * OSMesa name maps onto miniGL's mgl-prefixed export, so miniGL and Mesa's libOSMesa
 * can be linked into one process. Colour buffers: what Mesa 22.3 accepts -- OSMESA_RGBA,
 * OSMESA_BGRA, OSMESA_ARGB and OSMESA_RGB with GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or
 * GL_FLOAT, OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5 (OSMESA_BGR creates a context
 * that no type makes current, as in Mesa). miniGL renders 8 bits per channel: RGBA8
 * goes straight into the caller's buffer, the others are converted into it at glFlush,
 * glFinish and OSMesaGetColorBuffer. Depth 16/24/32, stencil 8, accumulation 16, and
 * the compatibility profile up to GL 1.5. Anything else fails the way OSMesa fails:
 * NULL from the create calls, GL_FALSE from OSMesaMakeCurrent.
 */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Colour buffer formats. */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* OSMesaPixelStore / OSMesaGetIntegerv parameters. */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP 0x11
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs attributes. */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

typedef struct MGLcontext *OSMesaContext;
typedef void (*OSMESAproc)(void);

#define OSMesaCreateContext mglOSMesaCreateContext
#define OSMesaCreateContextExt mglOSMesaCreateContextExt
#define OSMesaCreateContextAttribs mglOSMesaCreateContextAttribs
#define OSMesaDestroyContext mglOSMesaDestroyContext
#define OSMesaMakeCurrent mglOSMesaMakeCurrent
#define OSMesaGetCurrentContext mglOSMesaGetCurrentContext
#define OSMesaPixelStore mglOSMesaPixelStore
#define OSMesaGetIntegerv mglOSMesaGetIntegerv
#define OSMesaGetDepthBuffer mglOSMesaGetDepthBuffer
#define OSMesaGetColorBuffer mglOSMesaGetColorBuffer
#define OSMesaGetProcAddress mglOSMesaGetProcAddress
#define OSMesaColorClamp mglOSMesaColorClamp

MGL_EXPORT OSMesaContext mglOSMesaCreateContext(GLenum format, OSMesaContext sharelist);
MGL_EXPORT OSMesaContext mglOSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                   GLint accumBits, OSMesaContext sharelist);
MGL_EXPORT OSMesaContext mglOSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);
MGL_EXPORT void mglOSMesaDestroyContext(OSMesaContext ctx);
MGL_EXPORT GLboolean mglOSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width,
                                          GLsizei height);
MGL_EXPORT OSMesaContext mglOSMesaGetCurrentContext(void);
MGL_EXPORT void mglOSMesaPixelStore(GLint pname, GLint value);
MGL_EXPORT void mglOSMesaGetIntegerv(GLint pname, GLint *value);
MGL_EXPORT GLboolean mglOSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *bytesPerValue,
                                             void **buffer);
MGL_EXPORT GLboolean mglOSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format,
                                             void **buffer);
MGL_EXPORT OSMESAproc mglOSMesaGetProcAddress(const char *funcName);
MGL_EXPORT void mglOSMesaColorClamp(GLboolean enable);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
