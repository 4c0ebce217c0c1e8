#pragma once
// What the volume view draws over the picture to say where the world is: an orientation marker (a cube with its
// faces labelled R/L, A/P, S/I for anatomical volumes; an x, y, z axes triad otherwise) turned as the camera sees
// the world axes, and a scale bar of a round world length at the focal point. The GUI draws the same lines and
// labels with ImGui; `vislab render --annotations` rasterises them into the image.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/raycaster.h"

namespace vislab::render {

struct Overlay {
  struct Line {
    glm::vec2 a, b;  // pixels, row 0 at the top
    glm::vec3 color;
    float width = 1.5f;
  };
  struct Label {
    glm::vec2 centre;  // the text's centre, pixels
    std::string text;
    glm::vec3 color;
  };
  std::vector<Line> lines;
  std::vector<Label> labels;
};

// The marker in the bottom-left corner and the bar in the bottom-right of a w x h view of the volume.
Overlay orientationMarker(const VolumeCamera& cam, bool anatomical, int w, int h);
Overlay scaleBar(const VolumeCamera& cam, bool anatomical, int w, int h);
// A round length (1, 2 or 5 x 10^k) near `target`.
double roundLength(double target);
// Draws the overlay into the image (lines with their width, labels in stb_easy_font's pixel font at 2x).
void drawOverlay(Image& img, const Overlay& o);

}  // namespace vislab::render
