// A GLFW window and its OpenGL context, made current on this thread: visible for the viewer,
// hidden for rendering off screen (the context is what MuJoCo's renderer needs; the pictures
// are then drawn into its offscreen buffer). One at a time: it owns GLFW's initialisation.
#pragma once

#include <string>

struct GLFWwindow;

namespace terrapod::sim {

class GlWindow {
 public:
  // Throws InputError naming the display when none can be opened (no DISPLAY, or a display that
  // does not answer), so the command-line tool says so in one line with exit status 2.
  GlWindow(int width, int height, const std::string& title, bool visible);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  GLFWwindow* get() const { return window_; }
  bool ShouldClose() const;
  void SwapBuffers();
  // The framebuffer's size in pixels (not screen coordinates: they differ on high-DPI screens).
  void FramebufferSize(int& width, int& height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

// Why no window can be opened here, from the environment alone ("" if a display is set).
std::string MissingDisplay();

}  // namespace terrapod::sim
