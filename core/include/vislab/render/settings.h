#pragma once
#include <string>

#include <glm/glm.hpp>

#include "vislab/render/render_modes.h"  // Mode
#include "vislab/util/fields.h"
#include "vislab/volume/gradient.h"
#include "vislab/volume/sampling.h"

namespace vislab::render {

// How a sample is lit.
enum class Shading { None, Phong, Gooch, BlinnPhong };

// The names ("slicer", "mip", "average", "iso", "composite", "tf2d", "mida") and panel labels of Mode, from the mode
// table (render_modes.h).
const fields::EnumNames& modeNames();
// The names ("none", "phong", "gooch", "blinn-phong") and panel labels of Shading.
const fields::EnumNames& shadingNames();
const char* modeName(Mode m);             // modeNames()'s name of m
Mode modeFromName(const std::string& s);  // throws vislab::Error listing the choices
const char* shadingName(Shading s);       // shadingNames()'s name of s

// The settings every volume renderer reads (CPU ray caster, GPU ray caster, Raycaster panel).
struct RenderSettings {
  Mode mode = Mode::Composite;                                          // compositing with the 1D TF
  volume::Interpolation interpolation = volume::Interpolation::Linear;  // reconstruction
  float step = 1.0f;                             // sample distance in voxels (opacity corrected to a reference of 1)
  float isoValue = 0.5f;                         // iso-surface value (data units)
  glm::vec3 isoColor{0.8f, 0.8f, 0.2f};          // iso-surface colour (course default)
  bool bisection = true;                         // refine the iso hit by bisection
  int bisectionSteps = 16;                       // iteration cap (stops earlier when |f - iso| < 0.01)
  Shading shading = Shading::None;               // lighting of samples / the iso-surface
  glm::vec4 material{0.1f, 0.7f, 0.2f, 100.0f};  // k_a, k_d, k_s, alpha (course figures)
  bool lightAtEye = true;                        // light direction = view direction
  glm::vec3 lightDirection{1.0f, -1.0f, -1.0f};  // used when not at the eye (points from the light)
  volume::GradientScheme gradientScheme = volume::GradientScheme::Central;
  bool jitter = false;                     // per-pixel ray-start offset in [0, step) (removes wood-grain)
  int jitterSeed = 0;                      // changes the offsets (e.g. per frame)
  float earlyTermination = 0.99f;          // stop compositing when the accumulated opacity exceeds this
  bool opacityCorrection = true;           // a = 1 - (1 - a_tf)^step (off: the TF's opacity per sample as it is)
  float opacityUnitDistance = 0.0f;        // world distance the TF's opacity refers to (VTK's
                                           // ScalarOpacityUnitDistance); 0: the smallest spacing (one step of 1)
  bool emptySpaceSkipping = true;          // skip bricks the TF makes transparent
  glm::vec3 background{0.0f, 0.0f, 0.0f};  // colour behind the volume
  // Gooch et al. 1998 cool-to-warm shading (Shading::Gooch): k_cool = (0, 0, b) + alpha c, k_warm = (y, y, 0) +
  // beta c, mixed by (1 + N . L) / 2; silhouette darkening multiplies by min(1, |N . V| / edge) (0 = off).
  float goochBlue = 0.55f, goochYellow = 0.3f, goochAlpha = 0.25f, goochBeta = 0.5f;
  float goochEdge = 0.0f;
  // Local ambient occlusion (render/ambient_occlusion.h): colour x (1 - strength x occlusion); 0 = off.
  float aoStrength = 0.0f;
  float aoRadius = 6.0f;   // voxels
  int aoSamples = 16;      // directions
  float midaGamma = 0.0f;  // MIDA: -1 compositing (DVR), 0 MIDA, +1 MIP (Bruckner and Groller 2009)
  // Volume illustration (Rheingans and Ebert 2001), applied to composited samples; all off at 0.
  float boundaryK = 0.0f;      // k_gs: opacity x (k_gc + k_gs (|grad| / max)^k_ge), with k_gc = 1
  float boundaryExp = 1.0f;    // k_ge
  float silhouetteK = 0.0f;    // k_ss: opacity x (k_sc + k_ss (1 - |N . V|)^k_se), k_sc = 1
  float silhouetteExp = 2.0f;  // k_se
  float depthCueK = 0.0f;      // k_ds: colour mixed towards the background by k_ds d^k_de, d = depth in [0, 1]
  float depthCueExp = 1.0f;    // k_de
  glm::vec3 cropMin{0.0f};     // crop box, as fractions of the volume box per axis
  glm::vec3 cropMax{1.0f};
  bool clip = false;                       // cut the volume open with a plane
  glm::vec3 clipNormal{1.0f, 0.0f, 0.0f};  // the side the normal points to is removed
  float clipOffset = 0.0f;                 // plane position from the centre along the normal, in voxels
  // Meshes in the view (render/scene_meshes.h): the iso-surface the Surface panel extracts, a mesh file.
  glm::vec3 meshColor{0.92f, 0.86f, 0.76f};
  float meshOpacity = 1.0f;  // 1: opaque, the rays stop at it
};

// The part of a ray inside the crop box and on the kept side of the clipping plane: [t0, t1], false when
// empty. hi is the volume box corner dims - 1.
struct Ray;
bool visibleRange(const Ray& r, const RenderSettings& s, glm::vec3 hi, float& t0, float& t1);

// The step a ray marches by, in smallest spacings: the settings' step, or 1 where it is too small to march (at most
// 1e-4; a session or flag may say 0). Every renderer reads it through here.
inline float marchStep(const RenderSettings& s) {
  return s.step > 1e-4f ? s.step : 1.0f;
}

}  // namespace vislab::render
