#include "sim/gl_window.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

#include "terrapod/io/input_error.h"

namespace terrapod::sim {
namespace {

// GLFW reports errors through a callback; keep the last one for the exception
std::string g_glfw_error;
void KeepGlfwError(int, const char* description) { g_glfw_error = description; }

}  // namespace

std::string MissingDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display && *display) || (wayland && *wayland)) return "";
  return "no display: DISPLAY is not set";
}

GlWindow::GlWindow(int width, int height, const std::string& title, bool visible) {
  const std::string missing = MissingDisplay();
  if (!missing.empty()) throw InputError(missing);
  glfwSetErrorCallback(KeepGlfwError);
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    throw InputError(std::string("no display: cannot open ") + (display ? display : "") + ": " +
                     g_glfw_error);
  }
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw InputError("no OpenGL window on this display: " + g_glfw_error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(visible ? 1 : 0);  // the viewer waits for the screen; off screen nothing does
}

GlWindow::~GlWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlWindow::ShouldClose() const { return glfwWindowShouldClose(window_); }

void GlWindow::SwapBuffers() { glfwSwapBuffers(window_); }

void GlWindow::FramebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace terrapod::sim
