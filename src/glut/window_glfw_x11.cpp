// What the X server shows of a GLFW window (XGetImage of the window), for the window test:
// kept apart because Xlib's names (Window, Status, ...) clash with GLUT's internals.
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

// GLFW's native X11 access, declared as glfw3native.h declares it (that header also wants
// Xrandr's headers, which nothing here needs).
extern "C" Display *glfwGetX11Display(void);
extern "C" ::Window glfwGetX11Window(GLFWwindow *window);

#include <cstdint>
#include <vector>

namespace miniglut {

// RGBA8, bottom row first. False if the window is not an X11 one or cannot be read.
bool x11_window_pixels(GLFWwindow *window, int width, int height, std::vector<std::uint8_t> &rgba) {
  Display *display = glfwGetX11Display();
  ::Window xwindow = glfwGetX11Window(window);
  if (!display || !xwindow)
    return false;
  XSync(display, False);
  XImage *image = XGetImage(display, xwindow, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height),
                            AllPlanes, ZPixmap);
  if (!image)
    return false;
  rgba.resize(static_cast<size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      unsigned long p = XGetPixel(image, x, y);
      std::uint8_t *out = &rgba[(static_cast<size_t>(height - 1 - y) * width + x) * 4];
      auto channel = [p](unsigned long mask) {
        int shift = 0;
        while (mask && !(mask & 1)) {
          mask >>= 1;
          ++shift;
        }
        return static_cast<std::uint8_t>(((p >> shift) & mask) * 255 / (mask ? mask : 1));
      };
      out[0] = channel(image->red_mask);
      out[1] = channel(image->green_mask);
      out[2] = channel(image->blue_mask);
      out[3] = 255;
    }
  XDestroyImage(image);
  return true;
}

} // namespace miniglut
