#pragma once
// The ShaderToy view without OpenGL: each pass's prolog (the sampler type of every channel, the kind of pass), the
// frame clock (iFrame, and the reset when the lab's clock goes back), ShaderToy's iMouse, and the passes a frame
// draws. views/shadertoy_view.h builds the programs and targets from these; tests/model drives them headless.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/view_input.h"
#include "settings/state.h"

namespace vislab::app {

enum class PassKind { Image, Buffer, Cube, Sound };

// The prolog of a pass (base: shaders/shadertoy_prolog.glsl): a volume channel is a sampler3D, a cubemap or Cube A a
// samplerCube, every other a sampler2D; a buffer keeps the alpha its shader writes (shadertoy.com's buffers are RGBA:
// state kept in alpha), a cube pass calls mainCubemap per face, a sound pass mainSound (of the sample and time where
// soundText's mainSound takes an int, else of the time, as older shaders do).
std::string passProlog(const std::string& base, const std::array<ChannelSettings, 4>& channels, PassKind kind,
                       const std::string& soundText = "");

// The Buffer passes a frame draws, in order (A..D: indices 0..3): the enabled ones with a file.
std::vector<int> bufferPasses(const ShadertoySettings& s);
// Every pass's file, the image's first, then the enabled buffers', Cube A's and the sound's (empty ones left out).
std::vector<std::string> passFiles(const ShadertoySettings& s);

// iFrame and iMouse from frame to frame.
class ShadertoyClock {
 public:
  struct Frame {
    int frame;   // iFrame of this frame
    bool reset;  // the clock went back (Reset, a session): frame 0, the buffers start black again
  };
  // Starts the frame at lab time `time`.
  Frame begin(float time);
  // The iFrame of the next frame.
  int next() const { return frame_; }
  // ShaderToy's iMouse after this frame's input over an h pixels high view: xy the position while dragging (origin
  // bottom-left), zw where the click began; z > 0 while the button is down, w > 0 only on the click's frame.
  void updateMouse(const ViewInput& in, int h);
  glm::vec4 mouse() const { return mouse_; }

 private:
  int frame_ = 0;
  float lastTime_ = 0.0f;
  glm::vec4 mouse_{0.0f};
};

}  // namespace vislab::app
