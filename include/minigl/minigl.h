/*
 * miniGL context API: headless contexts for the OpenGL 1.5 fixed-function pipeline.
 *
 * A context owns GL state and a drawable: an RGBA8 colour buffer (the caller's memory
 * or an internal one) with optional depth, stencil and accumulation buffers. Make it
 * current on a thread, call GL through <GL/gl.h>, read the pixels back or write a PNG.
 * The current context is per thread; several contexts may be current on different
 * threads at once. <GL/osmesa.h> offers the same through the OSMesa API.
 *
 * C-compatible. Functions returning int return 1 on success and 0 on failure.
 */
#ifndef MINIGL_MINIGL_H
#define MINIGL_MINIGL_H

#include <stddef.h>

#if defined(__GNUC__) || defined(__clang__)
#define MGL_CONTEXT_API __attribute__((visibility("default")))
#else
#define MGL_CONTEXT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef struct MGLcontext MGLcontext;

typedef struct MGLconfig {
  int depth_bits;    /* 0, 16, 24 or 32 */
  int stencil_bits;  /* 0 or 8 */
  int accum_bits;    /* 0 or 16 bits per channel */
  int double_buffer; /* 0: single buffered, 1: double buffered */
} MGLconfig;

/* Pixel-store parameters of the bound colour buffer (mglContextPixelStore). */
#define MGL_ROW_LENGTH 0x10 /* pixels between rows of the colour buffer; 0 = width */
#define MGL_Y_UP 0x11       /* nonzero (default): row 0 is the bottom row */

/* Queries (mglGetContextInfo). */
#define MGL_WIDTH 0x20
#define MGL_HEIGHT 0x21
#define MGL_DEPTH_BITS 0x22
#define MGL_STENCIL_BITS 0x23
#define MGL_ACCUM_BITS 0x24
#define MGL_DOUBLE_BUFFER 0x25
#define MGL_THREADS 0x26 /* worker threads that rasterize the context's tiles */
#define MGL_UNIMPLEMENTED_CALLS 0x27 /* calls so far, in the process, that reached a feature not implemented yet */

/* Fills *config with the default: depth 24, stencil 8, no accumulation, single buffered. */
MGL_CONTEXT_API void mglDefaultConfig(MGLconfig *config);

/* Creates a context, or returns NULL if the configuration is not supported. */
MGL_CONTEXT_API MGLcontext *mglCreateContext(const MGLconfig *config);

/* Destroys a context; if it is current on the calling thread, no context is current after. */
MGL_CONTEXT_API void mglDestroyContext(MGLcontext *ctx);

/* Binds a width x height RGBA8 colour buffer (R, G, B, A bytes per pixel) and makes the
 * context current on the calling thread. With buffer NULL the context renders into a
 * buffer of its own. mglMakeCurrent(NULL, NULL, 0, 0) releases the current context. */
MGL_CONTEXT_API int mglMakeCurrent(MGLcontext *ctx, void *buffer, int width, int height);

/* The calling thread's current context, or NULL. */
MGL_CONTEXT_API MGLcontext *mglGetCurrentContext(void);

/* Sets MGL_ROW_LENGTH or MGL_Y_UP for the colour buffer of ctx. */
MGL_CONTEXT_API int mglContextPixelStore(MGLcontext *ctx, int pname, int value);

/* Reads MGL_WIDTH, MGL_HEIGHT, MGL_DEPTH_BITS and the like. */
MGL_CONTEXT_API int mglGetContextInfo(MGLcontext *ctx, int pname, int *value);

/* Completes all rendering, then copies the colour buffer GL_READ_BUFFER names (for a
 * double-buffered context the back unless glReadBuffer chose the front) as
 * width*height RGBA8 pixels, bottom row first, into rgba (4 * width * height bytes). */
MGL_CONTEXT_API int mglReadColor(MGLcontext *ctx, unsigned char *rgba);

/* Completes all rendering, then copies the depth buffer, bottom row first, as values
 * scaled to the full 32-bit range (as glReadPixels with GL_UNSIGNED_INT does). */
MGL_CONTEXT_API int mglReadDepth(MGLcontext *ctx, unsigned int *depth);

/* Sets how many threads rasterize ctx's tiles (1: only the calling thread; 0: the default,
 * the MINIGL_THREADS environment variable if set, else one per core). With ctx NULL, sets
 * the default for contexts created afterwards (0 restores the environment's). The image
 * is the same whatever the count. Returns 0 for a negative count. */
MGL_CONTEXT_API int mglSetThreads(MGLcontext *ctx, int threads);

/* Writes the colour buffer to a PNG file (top row first, as images are viewed). */
MGL_CONTEXT_API int mglWritePNG(MGLcontext *ctx, const char *path);

/* For a double-buffered context, copies the back buffer to the front: the buffer
 * mglMakeCurrent bound, or the context's own front when it bound NULL (glReadBuffer
 * and glDrawBuffer(GL_FRONT) reach it). The back keeps its pixels. */
MGL_CONTEXT_API void mglSwapBuffers(MGLcontext *ctx);

/* For a double-buffered context, fn(ctx, data) is called at glFlush and glFinish, once
 * the rendering before them is complete, when the draw buffer includes the front or did
 * since the last call: where a window system shows what was drawn into the front (Mesa
 * presents the front buffer then: st_manager_flush_frontbuffer). The front's pixels are
 * in the buffer mglMakeCurrent bound (or mglReadColor after glReadBuffer(GL_FRONT)).
 * fn NULL removes it. */
typedef void (*MGLfrontfunc)(MGLcontext *ctx, void *data);
MGL_CONTEXT_API void mglFrontBufferFunc(MGLcontext *ctx, MGLfrontfunc fn, void *data);

#ifdef __cplusplus
}
#endif

#endif /* MINIGL_MINIGL_H */
