#include "vislab/render/settings_fields.h"

#include "vislab/util/error.h"

namespace vislab::render {

namespace {
using fields::field;
using fields::kGpu;
using fields::kImage;
using fields::kPacketSafe;
using S = RenderSettings;
constexpr unsigned kAll = kImage | kGpu | kPacketSafe;  // a picture setting both back ends and the packets read

// What a ray computes and how it samples.
void modeRows(std::vector<RenderField>& t) {
  t.insert(
      t.end(),
      {
          field<&S::mode>({"mode", nullptr, -1, "--mode", "mode", "What a ray computes."}, 0, 0, kAll, &modeNames()),
          field<&S::interpolation>({"interpolation", "interp", -1, "--interp", "interpolation",
                                    "Reconstruction between voxels (the packets run trilinear only)."},
                                   0, 0, kAll, &volume::interpolationNames()),
          field<&S::step>({"step", nullptr, -1, "--step", "sample step",
                           "Distance between samples along a ray, in the volume's smallest spacing (voxels for "
                           "unit spacing; `vislab render --sample-distance` takes world units). Opacity is corrected "
                           "for the step (reference 1, or the opacity unit distance): a_i = 1 - (1 - a_tf)^step, so a "
                           "smaller step does not brighten the picture."},
                          0.01, 16.0, kAll),
          field<&S::jitter>({"jitter", nullptr, -1, "--jitter", "ray-start jitter",
                             "A per-pixel offset in [0, step) along each ray removes wood-grain rings. On by default "
                             "in the lab; the command line uses it only with --jitter."},
                            0, 1, kAll),
          field<&S::jitterSeed>({"jitterSeed", nullptr, -1, "--jitter-seed", "jitter seed",
                                 "Changes the per-pixel offsets of the jitter."},
                                0, 1 << 30, kAll),
          field<&S::isoValue>({"isoValue", nullptr, -1, "--iso", "iso value",
                               "Iso-surface value in data units (command line default: the middle of the value "
                               "range)."},
                              -1e30, 1e30, kAll | fields::kCliOwnDefault),
          field<&S::isoColor>({"isoColor", nullptr, -1, "--iso-color", "iso colour", "Iso-surface colour, RGB."}, 0, 1,
                              kAll),
          field<&S::bisection>({"bisection", nullptr, -1, "--no-bisection", "bisection",
                                "Refine the first sample at or above the iso value between it and the previous sample, "
                                "until |f - iso| < 0.01 or the step cap."},
                               0, 1, kAll),
          field<&S::bisectionSteps>({"bisectionSteps", nullptr, -1, "--bisection-steps", "bisection steps",
                                     "Most halvings of the iso bracket."},
                                    1, 64, kAll),
          field<&S::midaGamma>({"midaGamma", nullptr, -1, "--gamma", "gamma",
                                "MIDA (Bruckner and Groller 2009): -1 is compositing (DVR), 0 MIDA, +1 MIP."},
                               -1, 1, kAll),
      });
}

// Lighting: the gradient, the shading models, the light.
void lightingRows(std::vector<RenderField>& t) {
  t.insert(
      t.end(),
      {
          field<&S::shading>(
              {"shading", nullptr, -1, "--shading", "shading", "How samples are lit (the packets run none and Phong)."},
              0, 0, kAll, &shadingNames()),
          field<&S::gradientScheme>({"gradientScheme", "gradient", -1, "--gradient", "gradient",
                                     "Finite differences of the gradient that shading uses."},
                                    0, 0, kAll, &volume::gradientSchemeNames()),
          field<&S::material, 0>({"ambient", "material", 0, "--ambient", "k_a", "Ambient coefficient (course: 0.1)."},
                                 0, 1, kAll),
          field<&S::material, 1>({"diffuse", "material", 1, "--diffuse", "k_d", "Diffuse coefficient (course: 0.7)."},
                                 0, 1, kAll),
          field<&S::material, 2>(
              {"specular", "material", 2, "--specular", "k_s", "Specular coefficient (course: 0.2)."}, 0, 1, kAll),
          field<&S::material, 3>(
              {"specularPower", "material", 3, "--specular-power", "alpha", "Specular exponent (course: 100)."}, 1, 512,
              kAll),
          field<&S::lightAtEye>({"lightAtEye", nullptr, -1, "--no-light-at-eye", "light at the eye",
                                 "The light shines along the view direction; off: from the light direction."},
                                0, 1, kAll),
          field<&S::lightDirection>({"lightDirection", nullptr, -1, "--light-direction", "light direction",
                                     "Direction the light shines in (from the light), used when it is not at the eye."},
                                    -10, 10, kAll),
          field<&S::goochBlue>({"goochBlue", "gooch", 0, "--gooch-blue", "k_blue",
                                "Gooch et al. 1998: k_cool = (0, 0, k_blue) + alpha colour (default 0.55)."},
                               0, 1, kAll),
          field<&S::goochYellow>({"goochYellow", "gooch", 1, "--gooch-yellow", "k_yellow",
                                  "k_warm = (k_yellow, k_yellow, 0) + beta colour (default 0.3)."},
                                 0, 1, kAll),
          field<&S::goochAlpha>({"goochAlpha", "gooch", 2, "--gooch-alpha", "Gooch alpha",
                                 "Share of the base colour in the cool tone (default 0.25)."},
                                0, 1, kAll),
          field<&S::goochBeta>({"goochBeta", "gooch", 3, "--gooch-beta", "Gooch beta",
                                "Share of the base colour in the warm tone (default 0.5)."},
                               0, 1, kAll),
          field<&S::goochEdge>({"goochEdge", "gooch", 4, "--gooch-edge", "silhouette darkening",
                                "Colour x min(1, |N . V| / edge): surfaces seen edge-on go dark, drawing outlines. 0 = "
                                "off; 0.3 gives thin lines."},
                               0, 1, kAll),
      });
}

// Compositing and the extensions' terms.
void compositingRows(std::vector<RenderField>& t) {
  t.insert(
      t.end(),
      {
          field<&S::earlyTermination>({"earlyTermination", nullptr, -1, "--early-termination", "early termination",
                                       "Compositing stops when the accumulated opacity exceeds this."},
                                      0.5, 1, kAll),
          field<&S::opacityCorrection>(
              {"opacityCorrection", nullptr, -1, "--no-opacity-correction", "opacity correction",
               "a_i = 1 - (1 - a_tf)^step, so a smaller step does not brighten the picture. Off: "
               "each sample takes the TF's opacity as it is (the ray packets step aside)."},
              0, 1, kImage | kGpu),
          field<&S::opacityUnitDistance>(
              {"opacityUnitDistance", nullptr, -1, "--opacity-unit-distance", "opacity unit distance",
               "The world distance the TF's opacity is for (VTK's ScalarOpacityUnitDistance): a sample step of d "
               "world units gets 1 - (1 - a_tf)^(d / this). 0: the volume's smallest spacing, as a step of 1."},
              0, 1e6, kAll),
          field<&S::emptySpaceSkipping>({"emptySpaceSkipping", nullptr, -1, "--no-skipping", "empty-space skipping",
                                         "Skip bricks the TF makes transparent (exact: the picture stays the same)."},
                                        0, 1, kGpu | kPacketSafe),
          field<&S::background>(
              {"background", nullptr, -1, "--background", "background", "Colour behind the volume, RGB."}, 0, 1, kAll),
          field<&S::aoStrength>({"aoStrength", "ao", 0, "--ao", "AO strength",
                                 "Colour x (1 - strength x occlusion). Occlusion = the opacity a short ray collects, "
                                 "averaged over the sample directions (local ambient occlusion after Hernell et al. "
                                 "2007 / Kroes et al. 2015). 0 = off."},
                                0, 1, kImage | kGpu),
          field<&S::aoRadius>(
              {"aoRadius", "ao", 1, "--ao-radius", "AO radius", "Length of the occlusion rays, voxels."}, 1, 64,
              kImage | kGpu | kPacketSafe),
          field<&S::aoSamples>({"aoSamples", "ao", 2, "--ao-samples", "AO samples",
                                "Directions per point, spread evenly over the sphere. The occlusion grid is computed "
                                "once per transfer function, radius and sample count, on a coarse grid (at most 128 "
                                "points per axis)."},
                               1, 256, kImage | kGpu | kPacketSafe),
          field<&S::boundaryK>(
              {"boundaryK", "boundary", 0, "--boundary", "boundary k_gs",
               "Rheingans and Ebert 2001: opacity x (1 + k_gs (|grad| / max)^k_ge): material boundaries "
               "stand out. 0 = off."},
              0, 20, kImage | kGpu),
          field<&S::boundaryExp>({"boundaryExp", "boundary", 1, "--boundary-exp", "boundary k_ge",
                                  "Exponent of the boundary enhancement."},
                                 0.1, 4, kAll),
          field<&S::silhouetteK>({"silhouetteK", "silhouette", 0, "--silhouette", "silhouette k_ss",
                                  "Opacity x (1 + k_ss (1 - |N . V|)^k_se): surfaces seen edge-on stand out. 0 = off."},
                                 0, 20, kImage | kGpu),
          field<&S::silhouetteExp>({"silhouetteExp", "silhouette", 1, "--silhouette-exp", "silhouette k_se",
                                    "Exponent of the silhouette enhancement."},
                                   0.1, 8, kAll),
          field<&S::depthCueK>({"depthCueK", "depthCue", 0, "--depth-cue", "depth cue k_ds",
                                "Colour mixed towards the background by k_ds depth^k_de: far parts fade. 0 = off."},
                               0, 1, kImage | kGpu),
          field<&S::depthCueExp>(
              {"depthCueExp", "depthCue", 1, "--depth-cue-exp", "depth cue k_de", "Exponent of the depth cue."}, 0.1, 4,
              kAll),
      });
}

// The crop box and the clipping plane.
void cutRows(std::vector<RenderField>& t) {
  t.insert(
      t.end(),
      {
          field<&S::cropMin>({"cropMin", nullptr, -1, "--crop-min", "crop min",
                              "Crop box corner, as fractions of the volume box per axis."},
                             0, 1, kAll),
          field<&S::cropMax>({"cropMax", nullptr, -1, "--crop-max", "crop max", "The opposite corner of the crop box."},
                             0, 1, kAll),
          field<&S::clip>({"clip", nullptr, -1, "--clip", "clipping plane",
                           "Removes the side the normal points to, beyond `offset` voxels from the centre."},
                          0, 1, kAll),
          field<&S::clipNormal>({"clipNormal", nullptr, -1, "--clip-normal", "normal",
                                 "Normal of the clipping plane: the side it points to is removed."},
                                -1, 1, kAll),
          field<&S::clipOffset>({"clipOffset", nullptr, -1, "--clip-offset", "offset",
                                 "Plane position from the centre along the normal, voxels."},
                                -1e5, 1e5, kAll),
      });
}

// The meshes in the view.
void meshRows(std::vector<RenderField>& t) {
  t.insert(t.end(), {
                        field<&S::meshColor>({"meshColor", nullptr, -1, "--mesh-color", "mesh colour",
                                              "Colour of the meshes in the view (the surface, --mesh), RGB; lit with "
                                              "the lighting model (Phong where the volume is unlit)."},
                                             0, 1, kAll),
                        field<&S::meshOpacity>({"meshOpacity", nullptr, -1, "--mesh-opacity", "mesh opacity",
                                                "1: rays stop at the mesh. Below 1 the mesh is composited in depth "
                                                "order with the volume, up to 4 surfaces deep."},
                                               0, 1, kAll),
                    });
}

std::vector<RenderField> makeTable() {
  std::vector<RenderField> t;
  modeRows(t);
  lightingRows(t);
  compositingRows(t);
  cutRows(t);
  meshRows(t);
  return t;
}
}  // namespace

std::span<const RenderField> renderFields() {
  static const std::vector<RenderField> table = makeTable();
  return table;
}

const RenderField& renderField(std::string_view name) {
  return fields::row(renderFields(), name);
}

bool packetsAllowSettings(const RenderSettings& s) {
  static const RenderSettings defaults;
  for (const auto& f : renderFields())
    if (!f.has(kPacketSafe) && !(f.get(s) == f.get(defaults))) return false;
  return true;
}

std::vector<std::string> renderArguments(const RenderSettings& s, const RenderSettings& base) {
  std::vector<std::string> out;
  fields::appendArguments(renderFields(), s, base, out);
  return out;
}

}  // namespace vislab::render
