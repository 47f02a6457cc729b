/* A program with a typo: it must not build on either side. */
#include <GL/glut.h>

int main(int argc, char **argv) {
  glutInit(&argc, argv)
  glutCreateWindow("typo");
  return 0;
}
