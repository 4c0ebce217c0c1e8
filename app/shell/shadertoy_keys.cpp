// The window's keys as ShaderToy's keyboard texture (glsl/keyboard.h).
#include <imgui.h>

#include "shell/lab_shell.h"

namespace vislab::app {

// GLFW's key codes as the JavaScript key codes ShaderToy's keyboard texture is indexed by: letters, digits and
// space are the same; the others by this table.
namespace {
int jsKeyCode(int glfwKey) {
  if ((glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z) || (glfwKey >= GLFW_KEY_0 && glfwKey <= GLFW_KEY_9) ||
      glfwKey == GLFW_KEY_SPACE)
    return glfwKey;
  if (glfwKey >= GLFW_KEY_F1 && glfwKey <= GLFW_KEY_F12) return 112 + glfwKey - GLFW_KEY_F1;
  switch (glfwKey) {
    case GLFW_KEY_LEFT:
      return 37;
    case GLFW_KEY_UP:
      return 38;
    case GLFW_KEY_RIGHT:
      return 39;
    case GLFW_KEY_DOWN:
      return 40;
    case GLFW_KEY_ENTER:
      return 13;
    case GLFW_KEY_ESCAPE:
      return 27;
    case GLFW_KEY_TAB:
      return 9;
    case GLFW_KEY_BACKSPACE:
      return 8;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT:
      return 16;
    case GLFW_KEY_LEFT_CONTROL:
    case GLFW_KEY_RIGHT_CONTROL:
      return 17;
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT:
      return 18;
    default:
      return -1;
  }
}

}  // namespace

// The window's keys into ShaderToy's keyboard texture while the ShaderToy view is shown and no text field has the
// keyboard (a --keys track replaces them).
void readShadertoyKeys(Lab& lab) {
  if (!lab.model.keyTrack.empty() || !lab.window) return;
  const ImGuiIO& io = ImGui::GetIO();
  const bool listening = lab.state().view == ViewKind::ShaderToy && !io.WantCaptureKeyboard;
  bool down[256] = {};  // both shift keys are one code: gathered first
  for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST && key < IM_ARRAYSIZE(io.KeysDown); ++key)
    if (const int js = jsKeyCode(key); js >= 0) down[js] = down[js] || (listening && io.KeysDown[key]);
  for (int js = 0; js < 256; ++js) lab.model.keys.set(js, down[js]);
}

}  // namespace vislab::app
