/*
 * GL/freeglut_ext.h for miniGL: freeglut's additions to GLUT 3.7 that miniGL's GLUT
 * offers (constants as freeglut 3.4 defines them). Names are mapped onto mglut-prefixed
 * exports as in GL/freeglut_std.h. C-compatible.
 */
#ifndef __FREEGLUT_EXT_H__
#define __FREEGLUT_EXT_H__

#include <GL/freeglut_std.h>

#include <stdarg.h>

#define GLUT_KEY_NUM_LOCK                  0x006D
#define GLUT_KEY_BEGIN                     0x006E
#define GLUT_KEY_DELETE                    0x006F
#define GLUT_KEY_SHIFT_L                   0x0070
#define GLUT_KEY_SHIFT_R                   0x0071
#define GLUT_KEY_CTRL_L                    0x0072
#define GLUT_KEY_CTRL_R                    0x0073
#define GLUT_KEY_ALT_L                     0x0074
#define GLUT_KEY_ALT_R                     0x0075
#define GLUT_KEY_SUPER_L                   0x0076
#define GLUT_KEY_SUPER_R                   0x0077
#define GLUT_ACTIVE_SUPER                  0x0008
#define GLUT_ACTION_EXIT                   0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS   1
#define GLUT_ACTION_CONTINUE_EXECUTION     2
#define GLUT_CREATE_NEW_CONTEXT            0
#define GLUT_USE_CURRENT_CONTEXT           1
#define GLUT_FORCE_INDIRECT_CONTEXT        0
#define GLUT_ALLOW_DIRECT_CONTEXT          1
#define GLUT_TRY_DIRECT_CONTEXT            2
#define GLUT_FORCE_DIRECT_CONTEXT          3
#define GLUT_INIT_STATE                    0x007C
#define GLUT_ACTION_ON_WINDOW_CLOSE        0x01F9
#define GLUT_WINDOW_BORDER_WIDTH           0x01FA
#define GLUT_WINDOW_BORDER_HEIGHT          0x01FB
#define GLUT_WINDOW_HEADER_HEIGHT          0x01FB
#define GLUT_VERSION                       0x01FC
#define GLUT_RENDERING_CONTEXT             0x01FD
#define GLUT_DIRECT_RENDERING              0x01FE
#define GLUT_FULL_SCREEN                   0x01FF
#define GLUT_SKIP_STALE_MOTION_EVENTS      0x0204
#define GLUT_GEOMETRY_VISUALIZE_NORMALS    0x0205
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS    0x0206
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207
#define GLUT_WINDOW_SRGB                   0x007D
#define GLUT_AUX                           0x1000
#define GLUT_AUX1                          0x1000
#define GLUT_AUX2                          0x2000
#define GLUT_AUX3                          0x4000
#define GLUT_AUX4                          0x8000
#define GLUT_INIT_MAJOR_VERSION            0x0200
#define GLUT_INIT_MINOR_VERSION            0x0201
#define GLUT_INIT_FLAGS                    0x0202
#define GLUT_INIT_PROFILE                  0x0203
#define GLUT_DEBUG                         0x0001
#define GLUT_FORWARD_COMPATIBLE            0x0002
#define GLUT_CORE_PROFILE                  0x0001
#define GLUT_COMPATIBILITY_PROFILE         0x0002
#define GLUT_SPACEBALL_BUTTON_A            0x0001
#define GLUT_SPACEBALL_BUTTON_B            0x0002
#define GLUT_SPACEBALL_BUTTON_C            0x0004
#define GLUT_SPACEBALL_BUTTON_D            0x0008
#define GLUT_SPACEBALL_BUTTON_E            0x0010
#define GLUT_APPSTATUS_PAUSE               0x0001
#define GLUT_APPSTATUS_RESUME              0x0002
#define GLUT_CAPTIONLESS                   0x0400
#define GLUT_BORDERLESS                    0x0800
#define GLUT_SRGB                          0x1000

#ifdef __cplusplus
extern "C" {
#endif

#define glutMainLoopEvent mglutMainLoopEvent
#define glutBitmapString mglutBitmapString
#define glutBitmapHeight mglutBitmapHeight
#define glutStrokeString mglutStrokeString
#define glutStrokeHeight mglutStrokeHeight
#define glutStrokeWidthf mglutStrokeWidthf
#define glutStrokeLengthf mglutStrokeLengthf
#define glutLeaveMainLoop mglutLeaveMainLoop
#define glutExit mglutExit
#define glutFullScreenToggle mglutFullScreenToggle
#define glutLeaveFullScreen mglutLeaveFullScreen
#define glutMouseWheelFunc mglutMouseWheelFunc
#define glutCloseFunc mglutCloseFunc
#define glutWMCloseFunc mglutWMCloseFunc
#define glutMenuDestroyFunc mglutMenuDestroyFunc
#define glutPositionFunc mglutPositionFunc
#define glutSetOption mglutSetOption
#define glutGetWindowData mglutGetWindowData
#define glutSetWindowData mglutSetWindowData
#define glutGetMenuData mglutGetMenuData
#define glutSetMenuData mglutSetMenuData
#define glutWireRhombicDodecahedron mglutWireRhombicDodecahedron
#define glutSolidRhombicDodecahedron mglutSolidRhombicDodecahedron
#define glutInitContextVersion mglutInitContextVersion
#define glutInitContextFlags mglutInitContextFlags
#define glutInitContextProfile mglutInitContextProfile
#define glutInitErrorFunc mglutInitErrorFunc
#define glutInitWarningFunc mglutInitWarningFunc

FGAPI void FGAPIENTRY glutMainLoopEvent(void);
FGAPI void FGAPIENTRY glutBitmapString(void *font, const unsigned char *string);
FGAPI int FGAPIENTRY glutBitmapHeight(void *font);
FGAPI void FGAPIENTRY glutStrokeString(void *font, const unsigned char *string);
FGAPI GLfloat FGAPIENTRY glutStrokeHeight(void *font);
FGAPI GLfloat FGAPIENTRY glutStrokeWidthf(void *font, int character);
FGAPI GLfloat FGAPIENTRY glutStrokeLengthf(void *font, const unsigned char *string);
FGAPI void FGAPIENTRY glutLeaveMainLoop(void);
FGAPI void FGAPIENTRY glutExit(void);
FGAPI void FGAPIENTRY glutFullScreenToggle(void);
FGAPI void FGAPIENTRY glutLeaveFullScreen(void);
FGAPI void FGAPIENTRY glutMouseWheelFunc(void (*callback)(int wheel, int direction, int x, int y));
FGAPI void FGAPIENTRY glutCloseFunc(void (*callback)(void));
FGAPI void FGAPIENTRY glutWMCloseFunc(void (*callback)(void));
FGAPI void FGAPIENTRY glutMenuDestroyFunc(void (*callback)(void));
FGAPI void FGAPIENTRY glutPositionFunc(void (*callback)(int x, int y));
FGAPI void FGAPIENTRY glutSetOption(GLenum option, int value);
FGAPI void *FGAPIENTRY glutGetWindowData(void);
FGAPI void FGAPIENTRY glutSetWindowData(void *data);
FGAPI void *FGAPIENTRY glutGetMenuData(void);
FGAPI void FGAPIENTRY glutSetMenuData(void *data);
FGAPI void FGAPIENTRY glutWireRhombicDodecahedron(void);
FGAPI void FGAPIENTRY glutSolidRhombicDodecahedron(void);
FGAPI void FGAPIENTRY glutInitContextVersion(int majorVersion, int minorVersion);
FGAPI void FGAPIENTRY glutInitContextFlags(int flags);
FGAPI void FGAPIENTRY glutInitContextProfile(int profile);
/* freeglut's handlers for its error and warning messages. A warning handler replaces the
   message on stderr. miniglut's errors are fatal whatever the handler does: if it returns
   the program exits with status 1, as without one; a C++ handler may throw instead, and
   GLUT's state stays consistent for the program to go on (the fuzzers do). */
FGAPI void FGAPIENTRY glutInitErrorFunc(void (*callback)(const char *fmt, va_list ap));
FGAPI void FGAPIENTRY glutInitWarningFunc(void (*callback)(const char *fmt, va_list ap));

#ifdef __cplusplus
}
#endif

#endif /* __FREEGLUT_EXT_H__ */
