#include "vislab/render/march_plan.h"

#include <cctype>
#include <limits>

#include "ray_packets.h"
#include "vislab/render/raycaster.h"

namespace vislab::render {

bool usesBoundVolume(Mode m) {
  return m == Mode::Mip || m == Mode::Composite;
}

MarchPlan planSkipping(const RenderSettings& s, const tf::TfTable& tf, bool hasBound, bool hasBricks) {
  MarchPlan p;
  p.transparentBelow = tf.transparentBelow();  // once per render, not once per ray
  if (!s.emptySpaceSkipping || !usesBoundVolume(s.mode)) return p;
  const bool transparentRun = p.transparentBelow > std::numeric_limits<float>::lowest();
  p.boundJump = hasBound && s.interpolation == volume::Interpolation::Linear && (s.mode == Mode::Mip || transparentRun);
  p.brickSkip = !p.boundJump && hasBricks;
  return p;
}

MarchPlan planMarch(const Scene& sc, const RenderSettings& s) {
  const bool hasBound = sc.volume && sc.skipBound && !sc.skipBound->empty() && sc.skipBound->dims == sc.volume->dims;
  const bool hasBricks =
      sc.bricks && !sc.bricks->maxV.empty() && (s.mode != Mode::Composite || !sc.bricks->empty.empty());
  MarchPlan p = planSkipping(s, sc.tf, hasBound, hasBricks);
  p.mipPackets = detail::mipPacketApplies(sc, s);
  p.compositePackets = detail::compositePacketApplies(sc, s);
  return p;
}

std::string glslEnumConstants() {
  std::string out;
  auto block = [&](const char* prefix, const fields::EnumNames& names) {
    for (int i = 0; i < names.count(); ++i) {
      std::string name = names.name(i);
      for (char& ch : name)  // "blinn-phong" -> BLINN_PHONG
        ch = std::isalnum(static_cast<unsigned char>(ch))
                 ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch)))
                 : '_';
      out += "#define " + std::string(prefix) + name + " " + std::to_string(i) + "\n";
    }
  };
  block("MODE_", modeNames());
  block("SHADING_", shadingNames());
  block("INTERPOLATION_", volume::interpolationNames());
  return out;
}

std::string gpuDefines(const RenderSettings& s, const MarchPlan& plan, bool occlusion) {
  std::string d = "#define MODE " + std::to_string(static_cast<int>(s.mode)) + "\n#define SHADING " +
                  std::to_string(static_cast<int>(s.shading)) + "\n#define INTERPOLATION " +
                  std::to_string(static_cast<int>(s.interpolation)) + "\n";
  if (s.boundaryK > 0.0f || s.silhouetteK > 0.0f) d += "#define ILLUSTRATE 1\n";
  if (s.depthCueK > 0.0f) d += "#define DEPTH_CUE 1\n";
  if (occlusion && s.aoStrength > 0.0f) d += "#define AMBIENT 1\n";
  if ((s.step != 1.0f || s.opacityUnitDistance > 0.0f) && s.opacityCorrection) d += "#define CORRECT_OPACITY 1\n";
  if (plan.boundJump) d += "#define BOUND_SKIP 1\n";
  if (plan.brickSkip) d += "#define SKIP_BRICKS 1\n";
  return d;
}

}  // namespace vislab::render
