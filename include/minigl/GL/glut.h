/* GL/glut.h for miniGL: the GLUT 3.7 API, as freeglut's glut.h (see GL/freeglut_std.h). */
#ifndef __GLUT_H__
#define __GLUT_H__
#include <GL/freeglut_std.h>
#endif
