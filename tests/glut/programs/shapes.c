/*
 * Every GLUT shape, solid (lit, smooth) and wire, in a grid: the vertex order and the
 * normals freeglut gives them decide these pixels. argv[1] picks the set:
 * "solid" or "wire".
 */
#include <GL/freeglut.h>
#include <string.h>

static int wire = 0;

static void place(int i) {
  glLoadIdentity();
  glTranslatef(-3.0f + 2.0f * (i % 4), 2.0f - 2.0f * (i / 4), -10.0f);
  glRotatef(25.0f + 7.0f * i, 1.0f, 0.3f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int i = 0; i < 12; ++i) {
    place(i);
    switch (i) {
    case 0: wire ? glutWireCube(1.2) : glutSolidCube(1.2); break;
    case 1: wire ? glutWireSphere(0.8, 16, 12) : glutSolidSphere(0.8, 16, 12); break;
    case 2: wire ? glutWireCone(0.7, 1.4, 14, 5) : glutSolidCone(0.7, 1.4, 14, 5); break;
    case 3: wire ? glutWireTorus(0.25, 0.6, 10, 18) : glutSolidTorus(0.25, 0.6, 10, 18); break;
    case 4: glScalef(0.8f, 0.8f, 0.8f); wire ? glutWireTetrahedron() : glutSolidTetrahedron(); break;
    case 5: glScalef(0.8f, 0.8f, 0.8f); wire ? glutWireOctahedron() : glutSolidOctahedron(); break;
    case 6: glScalef(0.45f, 0.45f, 0.45f); wire ? glutWireDodecahedron() : glutSolidDodecahedron(); break;
    case 7: glScalef(0.8f, 0.8f, 0.8f); wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    case 8: glScalef(0.7f, 0.7f, 0.7f); wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron(); break;
    case 9: wire ? glutWireSphere(0.8, 7, 3) : glutSolidSphere(0.8, 7, 3); break;
    case 10: wire ? glutWireTorus(0.1, 0.7, 4, 30) : glutSolidTorus(0.1, 0.7, 4, 30); break;
    case 11: wire ? glutWireTeapot(0.6) : glutSolidTeapot(0.6); break;
    }
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.5, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  wire = argc > 1 && strcmp(argv[1], "wire") == 0;
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 300);
  glutCreateWindow(wire ? "shapes wire" : "shapes solid");
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  if (!wire) {
    GLfloat position[] = {2.0f, 3.0f, 4.0f, 0.0f};
    GLfloat diffuse[] = {0.9f, 0.8f, 0.6f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glEnable(GL_NORMALIZE);
  } else {
    glColor3f(0.9f, 0.9f, 0.6f);
  }
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
