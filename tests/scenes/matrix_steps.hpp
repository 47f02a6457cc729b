// The names of the steps of the matrix_values scene (core_scenes.cpp), side-neutral so
// that the render tests can name the command whose resulting matrix differs.
#pragma once

namespace mgl::scenes {

inline constexpr const char* kMatrixStepNames[] = {
    "glRotatef(35, 1, 0.3, 0)",
    "glRotatef(30, 0, 0, 1)",
    "glRotated(-47.5, 0, 0, 2)",
    "glRotatef(60, 1, 1, 1)",
    "glRotatef(400, 0, 1, 0)",
    "glRotatef(90, 1, 0, 0)",
    "glRotatef(10, 0, 0, 0) (zero axis)",
    "glTranslatef(0.3, -1.7, 2.5)",
    "glTranslated(1e-3, 7.25, -0.1)",
    "glScalef(1.3, 0.6, -1)",
    "glScaled(0.1, 3, 0.7)",
    "glLoadIdentity() (after the previous)",
    "glFrustum(-1, 1, -1, 1, 1.5, 20)",
    "glFrustum(-0.2, 1.4, -1.1, 0.6, 1, 8)",
    "glFrustum(-0.05, 0.05, -0.05, 0.05, 1, 100)",
    "glOrtho(-0.5, 2.5, -0.3, 1.2, -2, 2)",
    "glOrtho(0, 333, 0, 199, -1, 1)",
    "glOrtho(1, -1, -1, 1, 0.1, 0.6)",
    "glFrustum(-0.3, 0.7, -0.4, 0.45, 0.7, 9) (after the previous)",
    "glRotatef(20, 1e-5, 0, 0) (tiny x axis)",
    "glRotatef(20, 1e-5, 1e-5, 0) (tiny oblique axis)",
    "glRotatef(-70, 0, -2, 0)",
    "glLoadMatrixd(...)",
    "glMultMatrixf(...)",
    "glMultTransposeMatrixd(...)",
    "glLoadTransposeMatrixf(...)",
    "glPushMatrix(); glRotatef(33, 0.2, 0.4, 0.9); glPopMatrix() (after the previous)",
};

}  // namespace mgl::scenes
