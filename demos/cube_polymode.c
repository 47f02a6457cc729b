/* The textbook's section 5.2 on Example 8-1: a solid cube with front faces filled
   and back faces outlined (glPolygonMode(GL_FRONT, GL_FILL); glPolygonMode(GL_BACK,
   GL_LINE)), turned so that both kinds show. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glut.h>

void init(void)
{
glClearColor (0.0, 0.0, 0.0, 0.0);
glShadeModel (GL_FLAT);
glPolygonMode(GL_FRONT, GL_FILL);
glPolygonMode(GL_BACK, GL_LINE);
glPointSize(5.0);
glLineWidth(3.0);
}

void display(void)
{
glClear (GL_COLOR_BUFFER_BIT);
glLoadIdentity ();
gluLookAt (0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
glRotatef (30.0, 1.0, 1.0, 0.0);
glScalef (1.0, 2.0, 1.0);
glColor3f (0.3, 0.5, 1.0);
glutSolidCube (1.0);
glTranslatef (1.2, 0.0, 0.0);
glFrontFace (GL_CW);   /* the outside now counts as the back: outlined */
glColor3f (1.0, 0.8, 0.2);
glutSolidCube (0.8);
glFrontFace (GL_CCW);
glFlush ();
}

void reshape (int w, int h)
{
glViewport (0, 0, (GLsizei) w, (GLsizei) h);
glMatrixMode (GL_PROJECTION);
glLoadIdentity ();
glFrustum (-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
glMatrixMode (GL_MODELVIEW);
}

int main(int argc, char** argv)
{
glutInit(&argc, argv);
glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
glutInitWindowSize (500, 500);
glutCreateWindow (argv[0]);
init ();
glutDisplayFunc(display);
glutReshapeFunc(reshape);
glutMainLoop();
return 0;
}
