/* GL/freeglut.h for miniGL: GLUT 3.7 and freeglut's additions (GL/freeglut_std.h, GL/freeglut_ext.h). */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__
#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>
#endif
