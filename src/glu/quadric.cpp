// Quadrics (GLU 1.3 § 6): gluSphere, gluCylinder, gluDisk, gluPartialDisk in every draw
// style, normal mode, orientation, with or without texture coordinates.
//
// Pictures must agree with programs on SGI's libGLU, so the primitives, the vertex
// order, and every normal, texture coordinate and position are libGLU's, computed in
// its precisions: angles rounded to float before sin/cos is taken in double, caches of
// float, products of floats in float. Where libGLU reads caches it never filled (flat
// normals with GLU_POINT, and GLU_SILHOUETTE's radial lines; the apex normal of a
// smooth sphere with more stacks than slices), its output is undefined; here those
// caches hold the smooth normals.
#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <new>

struct GLUquadric {
  GLenum normals = GLU_SMOOTH;
  GLboolean texture = GL_FALSE;
  GLenum orientation = GLU_OUTSIDE;
  GLenum draw_style = GLU_FILL;
  void(GLAPIENTRY* error_callback)(GLenum) = nullptr;
};

namespace {

constexpr double kPi = 3.14159265358979323846;
// libGLU's cache size: slices (and the sphere's stacks) are clamped below it.
constexpr int kCache = 240;

void report(GLUquadric* q, GLenum error) {
  if (q->error_callback) q->error_callback(error);
}

float sinf_of(float angle) { return static_cast<float>(std::sin(static_cast<double>(angle))); }
float cosf_of(float angle) { return static_cast<float>(std::cos(static_cast<double>(angle))); }

}  // namespace

extern "C" {

GLUquadric* GLAPIENTRY gluNewQuadric(void) { return new (std::nothrow) GLUquadric; }

void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) { delete quad; }

void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr fn) {
  if (!quad) return;
  if (which != GLU_ERROR) return report(quad, GLU_INVALID_ENUM);
  quad->error_callback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(fn);
}

void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  if (!quad) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE) return report(quad, GLU_INVALID_ENUM);
  quad->normals = normal;
}

void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
  if (quad) quad->texture = texture;
}

void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  if (!quad) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return report(quad, GLU_INVALID_ENUM);
  quad->orientation = orientation;
}

void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  if (!quad) return;
  if (draw != GLU_POINT && draw != GLU_LINE && draw != GLU_FILL && draw != GLU_SILHOUETTE)
    return report(quad, GLU_INVALID_ENUM);
  quad->draw_style = draw;
}

void GLAPIENTRY gluCylinder(GLUquadric* q, GLdouble base, GLdouble top, GLdouble height, GLint slices,
                            GLint stacks) {
  if (!q) return;
  if (slices >= kCache) slices = kCache - 1;
  if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) return report(q, GLU_INVALID_VALUE);
  const float delta_radius = static_cast<float>(base - top);
  const float length = static_cast<float>(std::sqrt(delta_radius * delta_radius + height * height));
  if (length == 0.0f) return report(q, GLU_INVALID_VALUE);

  // Positions on the unit circle (sin, cos), the normals at them (2) and the normals
  // of the faces between them, half a slice earlier (3).
  float sin1[kCache], cos1[kCache], sin2[kCache], cos2[kCache], sin3[kCache], cos3[kCache];
  const bool outside = q->orientation == GLU_OUTSIDE;
  const float z_normal = delta_radius / length;
  const float xy_ratio = static_cast<float>(height / length);
  for (int i = 0; i < slices; ++i) {
    const float angle = static_cast<float>(2 * kPi * i / slices);
    const float s = outside ? xy_ratio : -xy_ratio;
    sin2[i] = static_cast<float>(s * std::sin(static_cast<double>(angle)));
    cos2[i] = static_cast<float>(s * std::cos(static_cast<double>(angle)));
    sin1[i] = sinf_of(angle);
    cos1[i] = cosf_of(angle);
    const float face = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    sin3[i] = static_cast<float>(s * std::sin(static_cast<double>(face)));
    cos3[i] = static_cast<float>(s * std::cos(static_cast<double>(face)));
  }
  sin1[slices] = sin1[0], cos1[slices] = cos1[0];
  sin2[slices] = sin2[0], cos2[slices] = cos2[0];
  sin3[slices] = sin3[0], cos3[slices] = cos3[0];

  // The normal of a vertex in a strip or ring: the face's under GLU_FLAT.
  auto strip_normal = [&](int i) {
    if (q->normals == GLU_FLAT) glNormal3f(sin3[i], cos3[i], z_normal);
    else if (q->normals == GLU_SMOOTH) glNormal3f(sin2[i], cos2[i], z_normal);
  };
  auto tex = [&](int i, int j) {
    if (q->texture) glTexCoord2f(1 - static_cast<float>(i) / slices, static_cast<float>(j) / stacks);
  };
  auto z_at = [&](int j) { return static_cast<float>(j * height / stacks); };
  auto radius_at = [&](int j) { return static_cast<float>(base - delta_radius * (static_cast<float>(j) / stacks)); };
  // One circle of the cylinder at stack j, as a line strip.
  auto ring = [&](int j) {
    const float z = z_at(j), r = radius_at(j);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      strip_normal(i);
      tex(i, j);
      glVertex3f(r * sin1[i], r * cos1[i], z);
    }
    glEnd();
  };

  switch (q->draw_style) {
    case GLU_FILL:
      for (int j = 0; j < stacks; ++j) {
        const float z_low = z_at(j), z_high = z_at(j + 1);
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          strip_normal(i);
          // Inside, the strip's two rows are swapped so that its quads face inwards.
          if (outside) {
            tex(i, j);
            glVertex3f(r_low * sin1[i], r_low * cos1[i], z_low);
            tex(i, j + 1);
            glVertex3f(r_high * sin1[i], r_high * cos1[i], z_high);
          } else {
            tex(i, j + 1);
            glVertex3f(r_high * sin1[i], r_high * cos1[i], z_high);
            tex(i, j);
            glVertex3f(r_low * sin1[i], r_low * cos1[i], z_low);
          }
        }
        glEnd();
      }
      break;
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        if (q->normals != GLU_NONE) glNormal3f(sin2[i], cos2[i], z_normal);
        for (int j = 0; j <= stacks; ++j) {
          const float r = radius_at(j);
          tex(i, j);
          glVertex3f(r * sin1[i], r * cos1[i], z_at(j));
        }
      }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      // GLU_LINE adds the inner rings to the silhouette's two end rings and lines.
      if (q->draw_style == GLU_LINE)
        for (int j = 1; j < stacks; ++j) ring(j);
      ring(0);
      ring(stacks);
      for (int i = 0; i < slices; ++i) {
        if (q->normals != GLU_NONE) glNormal3f(sin2[i], cos2[i], 0.0f);
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          const float r = radius_at(j);
          tex(i, j);
          glVertex3f(r * sin1[i], r * cos1[i], z_at(j));
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

void GLAPIENTRY gluPartialDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops,
                               GLdouble start, GLdouble sweep) {
  if (!q) return;
  if (slices >= kCache) slices = kCache - 1;
  if (slices < 2 || loops < 1 || !(outer > 0.0) || inner < 0.0 || inner > outer) return report(q, GLU_INVALID_VALUE);
  // libGLU's folding of the sweep: below -360 it becomes a whole turn.
  if (sweep < -360.0) sweep = 360.0;
  if (sweep > 360.0) sweep = 360.0;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const bool full = sweep == 360.0;
  // A partial disk has one more radial line than slices.
  const int slices2 = full ? slices : slices + 1;
  const float delta_radius = static_cast<float>(outer - inner);

  float sin1[kCache], cos1[kCache];
  const float offset = static_cast<float>(start / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const float angle = static_cast<float>(offset + ((kPi * sweep) / 180.0) * i / slices);
    sin1[i] = sinf_of(angle);
    cos1[i] = cosf_of(angle);
  }
  if (full) sin1[slices] = sin1[0], cos1[slices] = cos1[0];

  if (q->normals != GLU_NONE) glNormal3f(0.0f, 0.0f, q->orientation == GLU_OUTSIDE ? 1.0f : -1.0f);

  const bool outside = q->orientation == GLU_OUTSIDE;
  auto radius_at = [&](int j) {
    return static_cast<float>(outer - delta_radius * (static_cast<float>(j) / loops));
  };
  auto tex_scale = [&](float r) { return static_cast<float>(r / outer / 2); };
  auto vertex = [&](float r, float t, int i) {
    if (q->texture)
      glTexCoord2f(static_cast<float>(t * sin1[i] + 0.5), static_cast<float>(t * cos1[i] + 0.5));
    glVertex3f(r * sin1[i], r * cos1[i], 0.0f);
  };
  // One circle (or arc) of the disk at loop j, as a line strip.
  auto arc = [&](int j) {
    const float r = radius_at(j);
    const float t = q->texture ? tex_scale(r) : 0.0f;
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) vertex(r, t, i);
    glEnd();
  };
  // One radial line of the disk at slice i.
  auto radial = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) {
      const float r = radius_at(j);
      vertex(r, q->texture ? tex_scale(r) : 0.0f, i);
    }
    glEnd();
  };

  switch (q->draw_style) {
    case GLU_FILL: {
      int finish = loops;
      if (inner == 0.0) {
        // The innermost loop is a fan around the centre.
        finish = loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        if (q->texture) glTexCoord2f(0.5f, 0.5f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        const float r = static_cast<float>(outer - delta_radius * (static_cast<float>(loops - 1) / loops));
        const float t = q->texture ? tex_scale(r) : 0.0f;
        if (outside)
          for (int i = slices; i >= 0; --i) vertex(r, t, i);
        else
          for (int i = 0; i <= slices; ++i) vertex(r, t, i);
        glEnd();
      }
      for (int j = 0; j < finish; ++j) {
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        const float t_low = q->texture ? tex_scale(r_low) : 0.0f;
        const float t_high = q->texture ? tex_scale(r_high) : 0.0f;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (outside) {
            vertex(r_low, t_low, i);
            vertex(r_high, t_high, i);
          } else {
            vertex(r_high, t_high, i);
            vertex(r_low, t_low, i);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices2; ++i)
        for (int j = 0; j <= loops; ++j) {
          const float r = radius_at(j);
          vertex(r, q->texture ? tex_scale(r) : 0.0f, i);
        }
      glEnd();
      break;
    case GLU_LINE:
      if (inner == outer) {
        // A circle of radius `inner`, its texture coordinates on the unit disc's edge.
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (q->texture) glTexCoord2f(static_cast<float>(sin1[i] / 2 + 0.5), static_cast<float>(cos1[i] / 2 + 0.5));
          glVertex3f(static_cast<float>(inner * sin1[i]), static_cast<float>(inner * cos1[i]), 0.0f);
        }
        glEnd();
        break;
      }
      for (int j = 0; j <= loops; ++j) arc(j);
      for (int i = 0; i < slices2; ++i) radial(i);
      break;
    case GLU_SILHOUETTE:
      if (sweep < 360.0) {
        radial(0);
        radial(slices);
      }
      arc(0);
      if (inner != outer) arc(loops);
      break;
    default:
      break;
  }
}

void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

void GLAPIENTRY gluSphere(GLUquadric* q, GLdouble radius, GLint slices, GLint stacks) {
  if (!q) return;
  if (slices >= kCache) slices = kCache - 1;
  if (stacks >= kCache) stacks = kCache - 1;
  if (slices < 2 || stacks < 1 || radius < 0.0) return report(q, GLU_INVALID_VALUE);

  // a: around the z axis (slices), b: from +z to -z (stacks). 1: positions (b scaled
  // by the radius), 2: normals at the vertices, 3: normals of the faces, half a step
  // earlier.
  float sin1a[kCache], cos1a[kCache], sin2a[kCache], cos2a[kCache], sin3a[kCache], cos3a[kCache];
  float sin1b[kCache], cos1b[kCache], sin2b[kCache], cos2b[kCache], sin3b[kCache], cos3b[kCache];
  const bool outside = q->orientation == GLU_OUTSIDE;
  for (int i = 0; i < slices; ++i) {
    const float angle = static_cast<float>(2 * kPi * i / slices);
    sin1a[i] = sin2a[i] = sinf_of(angle);
    cos1a[i] = cos2a[i] = cosf_of(angle);
    const float face = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    sin3a[i] = sinf_of(face);
    cos3a[i] = cosf_of(face);
  }
  for (int j = 0; j <= stacks; ++j) {
    const float angle = static_cast<float>(kPi * j / stacks);
    const double s = std::sin(static_cast<double>(angle)), c = std::cos(static_cast<double>(angle));
    sin2b[j] = static_cast<float>(outside ? s : -s);
    cos2b[j] = static_cast<float>(outside ? c : -c);
    sin1b[j] = static_cast<float>(radius * s);
    cos1b[j] = static_cast<float>(radius * c);
    const float face = static_cast<float>(kPi * (j - 0.5) / stacks);
    const double fs = std::sin(static_cast<double>(face)), fc = std::cos(static_cast<double>(face));
    sin3b[j] = static_cast<float>(outside ? fs : -fs);
    cos3b[j] = static_cast<float>(outside ? fc : -fc);
  }
  sin1b[0] = 0;  // the poles are points
  sin1b[stacks] = 0;
  sin1a[slices] = sin1a[0], cos1a[slices] = cos1a[0];
  sin2a[slices] = sin2a[0], cos2a[slices] = cos2a[0];
  sin3a[slices] = sin3a[0], cos3a[slices] = cos3a[0];
  // libGLU indexes the slice cache by `stacks` for the south apex's normal (see the
  // file comment); beyond the filled part its value is undefined.
  for (int i = slices + 1; i <= stacks; ++i) sin2a[i] = sin2a[0], cos2a[i] = cos2a[0];

  auto tex = [&](int i, int j) {
    if (q->texture) glTexCoord2f(1 - static_cast<float>(i) / slices, 1 - static_cast<float>(j) / stacks);
  };
  auto ring_vertex = [&](float s, float z, int i) { glVertex3f(s * sin1a[i], s * cos1a[i], z); };

  switch (q->draw_style) {
    case GLU_FILL: {
      int start = 0, finish = stacks;
      float s3 = 0, c3 = 0, s4 = 0, c4 = 0;
      // Untextured, the caps are fans around the poles (textured, the poles need a
      // texture coordinate per adjacent vertex, so they are part of the strips).
      if (!q->texture) {
        start = 1;
        finish = stacks - 1;
        // North cap.
        float s2 = sin1b[1], z = cos1b[1];
        if (q->normals == GLU_FLAT) {
          s3 = sin3b[1], c3 = cos3b[1];
        } else if (q->normals == GLU_SMOOTH) {
          s3 = sin2b[1], c3 = cos2b[1];
          glNormal3f(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]);
        }
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(0.0f, 0.0f, static_cast<float>(radius));
        // Under GLU_FLAT each face's normal comes with its second vertex, so the
        // first rim vertex keeps the current normal.
        auto cap_vertex = [&](int i, bool flat_shifted) {
          if (q->normals == GLU_SMOOTH) glNormal3f(sin2a[i] * s3, cos2a[i] * s3, c3);
          else if (q->normals == GLU_FLAT) {
            if (!flat_shifted) glNormal3f(sin3a[i] * s3, cos3a[i] * s3, c3);
            else if (i != slices) glNormal3f(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3);
          }
          ring_vertex(s2, z, i);
        };
        if (outside)
          for (int i = slices; i >= 0; --i) cap_vertex(i, true);
        else
          for (int i = 0; i <= slices; ++i) cap_vertex(i, false);
        glEnd();
        // South cap.
        s2 = sin1b[stacks - 1], z = cos1b[stacks - 1];
        if (q->normals == GLU_FLAT) {
          s3 = sin3b[stacks], c3 = cos3b[stacks];
        } else if (q->normals == GLU_SMOOTH) {
          s3 = sin2b[stacks - 1], c3 = cos2b[stacks - 1];
          glNormal3f(sin2a[stacks] * sin2b[stacks], cos2a[stacks] * sin2b[stacks], cos2b[stacks]);
        }
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(0.0f, 0.0f, static_cast<float>(-radius));
        if (outside)
          for (int i = 0; i <= slices; ++i) cap_vertex(i, false);
        else
          for (int i = slices; i >= 0; --i) cap_vertex(i, true);
        glEnd();
      }
      for (int j = start; j < finish; ++j) {
        const float z_low = cos1b[j], z_high = cos1b[j + 1];
        const float s_low = sin1b[j], s_high = sin1b[j + 1];
        if (q->normals == GLU_FLAT) {
          s4 = sin3b[j + 1], c4 = cos3b[j + 1];
        } else if (q->normals == GLU_SMOOTH) {
          // The strip's first row is the lower stack outside, the upper inside.
          const int first = outside ? j + 1 : j, second = outside ? j : j + 1;
          s3 = sin2b[first], c3 = cos2b[first];
          s4 = sin2b[second], c4 = cos2b[second];
        }
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (q->normals == GLU_SMOOTH) glNormal3f(sin2a[i] * s3, cos2a[i] * s3, c3);
          if (outside) {
            tex(i, j + 1);
            ring_vertex(s_high, z_high, i);
          } else {
            tex(i, j);
            ring_vertex(s_low, z_low, i);
          }
          if (q->normals == GLU_SMOOTH) glNormal3f(sin2a[i] * s4, cos2a[i] * s4, c4);
          else if (q->normals == GLU_FLAT) glNormal3f(sin3a[i] * s4, cos3a[i] * s4, c4);
          if (outside) {
            tex(i, j);
            ring_vertex(s_low, z_low, i);
          } else {
            tex(i, j + 1);
            ring_vertex(s_high, z_high, i);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int j = 0; j <= stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
          if (q->normals != GLU_NONE) glNormal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          tex(i, j);
          ring_vertex(sin1b[j], cos1b[j], i);
        }
      }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      // Both draw the latitude circles and the meridians (libGLU draws no true
      // silhouette for the sphere).
      for (int j = 1; j < stacks; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (q->normals == GLU_FLAT) glNormal3f(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]);
          else if (q->normals == GLU_SMOOTH) glNormal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          tex(i, j);
          ring_vertex(sin1b[j], cos1b[j], i);
        }
        glEnd();
      }
      for (int i = 0; i < slices; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          if (q->normals == GLU_FLAT) glNormal3f(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]);
          else if (q->normals == GLU_SMOOTH) glNormal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          tex(i, j);
          glVertex3f(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]);
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

}  // extern "C"
