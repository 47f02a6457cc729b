/*
 * GL/glu.h for miniGL: GLU 1.3.
 *
 * miniGL's GLU exports each function as mglu<Name>; the #define in front of each
 * prototype maps the standard glu<Name> onto it, as GL/gl.h maps gl<Name> onto
 * mgl<Name>, so GLU code compiles unchanged and miniGL's GLU shares a process with
 * another libGLU (the tests run it beside Debian's). The enum values and the
 * signatures are those of GLU 1.3 (SGI's glu.h). Link with minigl_glu
 * (CMake: minigl::glu; pkg-config: minigl-glu).
 *
 * NURBS curves and trimmed surfaces are drawn through the evaluators (GLU_NURBS_RENDERER)
 * or handed to the GLU 1.3 tessellation callbacks (GLU_NURBS_TESSELLATOR); how their
 * tessellation relates to libGLU's is in docs/glu.md.
 */
#ifndef __glu_h__
#define __glu_h__

#include <GL/gl.h>

#ifndef GLAPIENTRY
#  define GLAPIENTRY
#endif
#ifndef GLAPIENTRYP
#  define GLAPIENTRYP GLAPIENTRY *
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define GLU_EXT_object_space_tess          1
#define GLU_EXT_nurbs_tessellator          1
#define GLU_FALSE                          0
#define GLU_TRUE                           1
#define GLU_VERSION_1_1                    1
#define GLU_VERSION_1_2                    1
#define GLU_VERSION_1_3                    1
#define GLU_VERSION                        100800
#define GLU_EXTENSIONS                     100801
#define GLU_INVALID_ENUM                   100900
#define GLU_INVALID_VALUE                  100901
#define GLU_OUT_OF_MEMORY                  100902
#define GLU_INCOMPATIBLE_GL_VERSION        100903
#define GLU_INVALID_OPERATION              100904
#define GLU_OUTLINE_POLYGON                100240
#define GLU_OUTLINE_PATCH                  100241
#define GLU_NURBS_ERROR                    100103
#define GLU_ERROR                          100103
#define GLU_NURBS_BEGIN                    100164
#define GLU_NURBS_BEGIN_EXT                100164
#define GLU_NURBS_VERTEX                   100165
#define GLU_NURBS_VERTEX_EXT               100165
#define GLU_NURBS_NORMAL                   100166
#define GLU_NURBS_NORMAL_EXT               100166
#define GLU_NURBS_COLOR                    100167
#define GLU_NURBS_COLOR_EXT                100167
#define GLU_NURBS_TEXTURE_COORD            100168
#define GLU_NURBS_TEX_COORD_EXT            100168
#define GLU_NURBS_END                      100169
#define GLU_NURBS_END_EXT                  100169
#define GLU_NURBS_BEGIN_DATA               100170
#define GLU_NURBS_BEGIN_DATA_EXT           100170
#define GLU_NURBS_VERTEX_DATA              100171
#define GLU_NURBS_VERTEX_DATA_EXT          100171
#define GLU_NURBS_NORMAL_DATA              100172
#define GLU_NURBS_NORMAL_DATA_EXT          100172
#define GLU_NURBS_COLOR_DATA               100173
#define GLU_NURBS_COLOR_DATA_EXT           100173
#define GLU_NURBS_TEXTURE_COORD_DATA       100174
#define GLU_NURBS_TEX_COORD_DATA_EXT       100174
#define GLU_NURBS_END_DATA                 100175
#define GLU_NURBS_END_DATA_EXT             100175
#define GLU_NURBS_ERROR1                   100251
#define GLU_NURBS_ERROR2                   100252
#define GLU_NURBS_ERROR3                   100253
#define GLU_NURBS_ERROR4                   100254
#define GLU_NURBS_ERROR5                   100255
#define GLU_NURBS_ERROR6                   100256
#define GLU_NURBS_ERROR7                   100257
#define GLU_NURBS_ERROR8                   100258
#define GLU_NURBS_ERROR9                   100259
#define GLU_NURBS_ERROR10                  100260
#define GLU_NURBS_ERROR11                  100261
#define GLU_NURBS_ERROR12                  100262
#define GLU_NURBS_ERROR13                  100263
#define GLU_NURBS_ERROR14                  100264
#define GLU_NURBS_ERROR15                  100265
#define GLU_NURBS_ERROR16                  100266
#define GLU_NURBS_ERROR17                  100267
#define GLU_NURBS_ERROR18                  100268
#define GLU_NURBS_ERROR19                  100269
#define GLU_NURBS_ERROR20                  100270
#define GLU_NURBS_ERROR21                  100271
#define GLU_NURBS_ERROR22                  100272
#define GLU_NURBS_ERROR23                  100273
#define GLU_NURBS_ERROR24                  100274
#define GLU_NURBS_ERROR25                  100275
#define GLU_NURBS_ERROR26                  100276
#define GLU_NURBS_ERROR27                  100277
#define GLU_NURBS_ERROR28                  100278
#define GLU_NURBS_ERROR29                  100279
#define GLU_NURBS_ERROR30                  100280
#define GLU_NURBS_ERROR31                  100281
#define GLU_NURBS_ERROR32                  100282
#define GLU_NURBS_ERROR33                  100283
#define GLU_NURBS_ERROR34                  100284
#define GLU_NURBS_ERROR35                  100285
#define GLU_NURBS_ERROR36                  100286
#define GLU_NURBS_ERROR37                  100287
#define GLU_AUTO_LOAD_MATRIX               100200
#define GLU_CULLING                        100201
#define GLU_SAMPLING_TOLERANCE             100203
#define GLU_DISPLAY_MODE                   100204
#define GLU_PARAMETRIC_TOLERANCE           100202
#define GLU_SAMPLING_METHOD                100205
#define GLU_U_STEP                         100206
#define GLU_V_STEP                         100207
#define GLU_NURBS_MODE                     100160
#define GLU_NURBS_MODE_EXT                 100160
#define GLU_NURBS_TESSELLATOR              100161
#define GLU_NURBS_TESSELLATOR_EXT          100161
#define GLU_NURBS_RENDERER                 100162
#define GLU_NURBS_RENDERER_EXT             100162
#define GLU_OBJECT_PARAMETRIC_ERROR        100208
#define GLU_OBJECT_PARAMETRIC_ERROR_EXT    100208
#define GLU_OBJECT_PATH_LENGTH             100209
#define GLU_OBJECT_PATH_LENGTH_EXT         100209
#define GLU_PATH_LENGTH                    100215
#define GLU_PARAMETRIC_ERROR               100216
#define GLU_DOMAIN_DISTANCE                100217
#define GLU_MAP1_TRIM_2                    100210
#define GLU_MAP1_TRIM_3                    100211
#define GLU_POINT                          100010
#define GLU_LINE                           100011
#define GLU_FILL                           100012
#define GLU_SILHOUETTE                     100013
#define GLU_SMOOTH                         100000
#define GLU_FLAT                           100001
#define GLU_NONE                           100002
#define GLU_OUTSIDE                        100020
#define GLU_INSIDE                         100021
#define GLU_TESS_BEGIN                     100100
#define GLU_BEGIN                          100100
#define GLU_TESS_VERTEX                    100101
#define GLU_VERTEX                         100101
#define GLU_TESS_END                       100102
#define GLU_END                            100102
#define GLU_TESS_ERROR                     100103
#define GLU_TESS_EDGE_FLAG                 100104
#define GLU_EDGE_FLAG                      100104
#define GLU_TESS_COMBINE                   100105
#define GLU_TESS_BEGIN_DATA                100106
#define GLU_TESS_VERTEX_DATA               100107
#define GLU_TESS_END_DATA                  100108
#define GLU_TESS_ERROR_DATA                100109
#define GLU_TESS_EDGE_FLAG_DATA            100110
#define GLU_TESS_COMBINE_DATA              100111
#define GLU_CW                             100120
#define GLU_CCW                            100121
#define GLU_INTERIOR                       100122
#define GLU_EXTERIOR                       100123
#define GLU_UNKNOWN                        100124
#define GLU_TESS_WINDING_RULE              100140
#define GLU_TESS_BOUNDARY_ONLY             100141
#define GLU_TESS_TOLERANCE                 100142
#define GLU_TESS_ERROR1                    100151
#define GLU_TESS_ERROR2                    100152
#define GLU_TESS_ERROR3                    100153
#define GLU_TESS_ERROR4                    100154
#define GLU_TESS_ERROR5                    100155
#define GLU_TESS_ERROR6                    100156
#define GLU_TESS_ERROR7                    100157
#define GLU_TESS_ERROR8                    100158
#define GLU_TESS_MISSING_BEGIN_POLYGON     100151
#define GLU_TESS_MISSING_BEGIN_CONTOUR     100152
#define GLU_TESS_MISSING_END_POLYGON       100153
#define GLU_TESS_MISSING_END_CONTOUR       100154
#define GLU_TESS_COORD_TOO_LARGE           100155
#define GLU_TESS_NEED_COMBINE_CALLBACK     100156
#define GLU_TESS_WINDING_ODD               100130
#define GLU_TESS_WINDING_NONZERO           100131
#define GLU_TESS_WINDING_POSITIVE          100132
#define GLU_TESS_WINDING_NEGATIVE          100133
#define GLU_TESS_WINDING_ABS_GEQ_TWO       100134
#define GLU_TESS_MAX_COORD                 1.0e150

typedef struct GLUnurbs GLUnurbs;
typedef struct GLUquadric GLUquadric;
typedef struct GLUtesselator GLUtesselator;
typedef GLUnurbs GLUnurbsObj;
typedef GLUquadric GLUquadricObj;
typedef GLUtesselator GLUtesselatorObj;
typedef GLUtesselator GLUtriangulatorObj;

#define GLU_TESS_MAX_COORD 1.0e150

typedef void (GLAPIENTRYP _GLUfuncptr)(void);

#define gluBeginCurve mgluBeginCurve
MGL_EXPORT void GLAPIENTRY mgluBeginCurve(GLUnurbs* nurb);
#define gluBeginPolygon mgluBeginPolygon
MGL_EXPORT void GLAPIENTRY mgluBeginPolygon(GLUtesselator* tess);
#define gluBeginSurface mgluBeginSurface
MGL_EXPORT void GLAPIENTRY mgluBeginSurface(GLUnurbs* nurb);
#define gluBeginTrim mgluBeginTrim
MGL_EXPORT void GLAPIENTRY mgluBeginTrim(GLUnurbs* nurb);
#define gluBuild1DMipmapLevels mgluBuild1DMipmapLevels
MGL_EXPORT GLint GLAPIENTRY mgluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
#define gluBuild1DMipmaps mgluBuild1DMipmaps
MGL_EXPORT GLint GLAPIENTRY mgluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, const void *data);
#define gluBuild2DMipmapLevels mgluBuild2DMipmapLevels
MGL_EXPORT GLint GLAPIENTRY mgluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
#define gluBuild2DMipmaps mgluBuild2DMipmaps
MGL_EXPORT GLint GLAPIENTRY mgluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *data);
#define gluBuild3DMipmapLevels mgluBuild3DMipmapLevels
MGL_EXPORT GLint GLAPIENTRY mgluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
#define gluBuild3DMipmaps mgluBuild3DMipmaps
MGL_EXPORT GLint GLAPIENTRY mgluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *data);
#define gluCheckExtension mgluCheckExtension
MGL_EXPORT GLboolean GLAPIENTRY mgluCheckExtension(const GLubyte *extName, const GLubyte *extString);
#define gluCylinder mgluCylinder
MGL_EXPORT void GLAPIENTRY mgluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks);
#define gluDeleteNurbsRenderer mgluDeleteNurbsRenderer
MGL_EXPORT void GLAPIENTRY mgluDeleteNurbsRenderer(GLUnurbs* nurb);
#define gluDeleteQuadric mgluDeleteQuadric
MGL_EXPORT void GLAPIENTRY mgluDeleteQuadric(GLUquadric* quad);
#define gluDeleteTess mgluDeleteTess
MGL_EXPORT void GLAPIENTRY mgluDeleteTess(GLUtesselator* tess);
#define gluDisk mgluDisk
MGL_EXPORT void GLAPIENTRY mgluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops);
#define gluEndCurve mgluEndCurve
MGL_EXPORT void GLAPIENTRY mgluEndCurve(GLUnurbs* nurb);
#define gluEndPolygon mgluEndPolygon
MGL_EXPORT void GLAPIENTRY mgluEndPolygon(GLUtesselator* tess);
#define gluEndSurface mgluEndSurface
MGL_EXPORT void GLAPIENTRY mgluEndSurface(GLUnurbs* nurb);
#define gluEndTrim mgluEndTrim
MGL_EXPORT void GLAPIENTRY mgluEndTrim(GLUnurbs* nurb);
#define gluErrorString mgluErrorString
MGL_EXPORT const GLubyte * GLAPIENTRY mgluErrorString(GLenum error);
#define gluGetNurbsProperty mgluGetNurbsProperty
MGL_EXPORT void GLAPIENTRY mgluGetNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat* data);
#define gluGetString mgluGetString
MGL_EXPORT const GLubyte * GLAPIENTRY mgluGetString(GLenum name);
#define gluGetTessProperty mgluGetTessProperty
MGL_EXPORT void GLAPIENTRY mgluGetTessProperty(GLUtesselator* tess, GLenum which, GLdouble* data);
#define gluLoadSamplingMatrices mgluLoadSamplingMatrices
MGL_EXPORT void GLAPIENTRY mgluLoadSamplingMatrices(GLUnurbs* nurb, const GLfloat *model, const GLfloat *perspective, const GLint *view);
#define gluLookAt mgluLookAt
MGL_EXPORT void GLAPIENTRY mgluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY, GLdouble upZ);
#define gluNewNurbsRenderer mgluNewNurbsRenderer
MGL_EXPORT GLUnurbs* GLAPIENTRY mgluNewNurbsRenderer(void);
#define gluNewQuadric mgluNewQuadric
MGL_EXPORT GLUquadric* GLAPIENTRY mgluNewQuadric(void);
#define gluNewTess mgluNewTess
MGL_EXPORT GLUtesselator* GLAPIENTRY mgluNewTess(void);
#define gluNextContour mgluNextContour
MGL_EXPORT void GLAPIENTRY mgluNextContour(GLUtesselator* tess, GLenum type);
#define gluNurbsCallback mgluNurbsCallback
MGL_EXPORT void GLAPIENTRY mgluNurbsCallback(GLUnurbs* nurb, GLenum which, _GLUfuncptr CallBackFunc);
#define gluNurbsCallbackData mgluNurbsCallbackData
MGL_EXPORT void GLAPIENTRY mgluNurbsCallbackData(GLUnurbs* nurb, GLvoid* userData);
#define gluNurbsCallbackDataEXT mgluNurbsCallbackDataEXT
MGL_EXPORT void GLAPIENTRY mgluNurbsCallbackDataEXT(GLUnurbs* nurb, GLvoid* userData);
#define gluNurbsCurve mgluNurbsCurve
MGL_EXPORT void GLAPIENTRY mgluNurbsCurve(GLUnurbs* nurb, GLint knotCount, GLfloat *knots, GLint stride, GLfloat *control, GLint order, GLenum type);
#define gluNurbsProperty mgluNurbsProperty
MGL_EXPORT void GLAPIENTRY mgluNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat value);
#define gluNurbsSurface mgluNurbsSurface
MGL_EXPORT void GLAPIENTRY mgluNurbsSurface(GLUnurbs* nurb, GLint sKnotCount, GLfloat* sKnots, GLint tKnotCount, GLfloat* tKnots, GLint sStride, GLint tStride, GLfloat* control, GLint sOrder, GLint tOrder, GLenum type);
#define gluOrtho2D mgluOrtho2D
MGL_EXPORT void GLAPIENTRY mgluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top);
#define gluPartialDisk mgluPartialDisk
MGL_EXPORT void GLAPIENTRY mgluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start, GLdouble sweep);
#define gluPerspective mgluPerspective
MGL_EXPORT void GLAPIENTRY mgluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar);
#define gluPickMatrix mgluPickMatrix
MGL_EXPORT void GLAPIENTRY mgluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint *viewport);
#define gluProject mgluProject
MGL_EXPORT GLint GLAPIENTRY mgluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble *model, const GLdouble *proj, const GLint *view, GLdouble* winX, GLdouble* winY, GLdouble* winZ);
#define gluPwlCurve mgluPwlCurve
MGL_EXPORT void GLAPIENTRY mgluPwlCurve(GLUnurbs* nurb, GLint count, GLfloat* data, GLint stride, GLenum type);
#define gluQuadricCallback mgluQuadricCallback
MGL_EXPORT void GLAPIENTRY mgluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr CallBackFunc);
#define gluQuadricDrawStyle mgluQuadricDrawStyle
MGL_EXPORT void GLAPIENTRY mgluQuadricDrawStyle(GLUquadric* quad, GLenum draw);
#define gluQuadricNormals mgluQuadricNormals
MGL_EXPORT void GLAPIENTRY mgluQuadricNormals(GLUquadric* quad, GLenum normal);
#define gluQuadricOrientation mgluQuadricOrientation
MGL_EXPORT void GLAPIENTRY mgluQuadricOrientation(GLUquadric* quad, GLenum orientation);
#define gluQuadricTexture mgluQuadricTexture
MGL_EXPORT void GLAPIENTRY mgluQuadricTexture(GLUquadric* quad, GLboolean texture);
#define gluScaleImage mgluScaleImage
MGL_EXPORT GLint GLAPIENTRY mgluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void *dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid* dataOut);
#define gluSphere mgluSphere
MGL_EXPORT void GLAPIENTRY mgluSphere(GLUquadric* quad, GLdouble radius, GLint slices, GLint stacks);
#define gluTessBeginContour mgluTessBeginContour
MGL_EXPORT void GLAPIENTRY mgluTessBeginContour(GLUtesselator* tess);
#define gluTessBeginPolygon mgluTessBeginPolygon
MGL_EXPORT void GLAPIENTRY mgluTessBeginPolygon(GLUtesselator* tess, GLvoid* data);
#define gluTessCallback mgluTessCallback
MGL_EXPORT void GLAPIENTRY mgluTessCallback(GLUtesselator* tess, GLenum which, _GLUfuncptr CallBackFunc);
#define gluTessEndContour mgluTessEndContour
MGL_EXPORT void GLAPIENTRY mgluTessEndContour(GLUtesselator* tess);
#define gluTessEndPolygon mgluTessEndPolygon
MGL_EXPORT void GLAPIENTRY mgluTessEndPolygon(GLUtesselator* tess);
#define gluTessNormal mgluTessNormal
MGL_EXPORT void GLAPIENTRY mgluTessNormal(GLUtesselator* tess, GLdouble valueX, GLdouble valueY, GLdouble valueZ);
#define gluTessProperty mgluTessProperty
MGL_EXPORT void GLAPIENTRY mgluTessProperty(GLUtesselator* tess, GLenum which, GLdouble data);
#define gluTessVertex mgluTessVertex
MGL_EXPORT void GLAPIENTRY mgluTessVertex(GLUtesselator* tess, GLdouble *location, GLvoid* data);
#define gluUnProject mgluUnProject
MGL_EXPORT GLint GLAPIENTRY mgluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble *model, const GLdouble *proj, const GLint *view, GLdouble* objX, GLdouble* objY, GLdouble* objZ);
#define gluUnProject4 mgluUnProject4
MGL_EXPORT GLint GLAPIENTRY mgluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW, const GLdouble *model, const GLdouble *proj, const GLint *view, GLdouble nearVal, GLdouble farVal, GLdouble* objX, GLdouble* objY, GLdouble* objZ, GLdouble* objW);

#ifdef __cplusplus
}
#endif

#endif /* __glu_h__ */
