// libFuzzer targets for the text parsers: npy (in memory), TF and TF2D JSON, session JSON, ParaView presets, the
// GLSL include resolver / annotation parser, and shadertoy.com's .bin volumes. VISLAB_FUZZ_KIND picks one.
#include <string>

#include "settings/session.h"
#include "settings/state.h"
#include "vislab/color/paraview_preset.h"
#include "vislab/glsl/annotations.h"
#include "vislab/glsl/preprocess.h"
#include "vislab/glsl/shadertoy_json.h"
#include "vislab/glsl/webgl_differences.h"
#include "vislab/io/npy.h"
#include "vislab/io/shadertoy_volume.h"
#include "vislab/tf/preset_tf.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if VISLAB_FUZZ_KIND == 0
    const auto a = vislab::io::parseNpy(std::vector<uint8_t>(data, data + size), "fuzz");
    size_t n = 1;
    for (size_t d : a.shape) n *= d;
    if (n != a.data.size()) __builtin_trap();
#elif VISLAB_FUZZ_KIND == 1
    const auto t = vislab::tf::parseTf(text, "fuzz");
    (void)vislab::tf::makeTable(t, 0.0f, 1.0f, 64).lookup(0.5f);
#elif VISLAB_FUZZ_KIND == 2
    const auto t = vislab::tf::parseTf2d(text, "fuzz");
    (void)t.evaluate(0.5f, 0.5f, 1.0f);
#elif VISLAB_FUZZ_KIND == 3
    vislab::app::AppState s;
    std::vector<std::string> warnings;
    vislab::app::sessionFromJson(text, "fuzz", s, warnings);
    (void)vislab::app::sessionToJson(s);
#elif VISLAB_FUZZ_KIND == 4
    for (const auto& p : vislab::color::parsePresets(text, "fuzz")) {
      for (double x : {p.lo(), 0.5 * (p.lo() + p.hi()), p.hi(), -1e300, 1e300}) {
        (void)vislab::color::presetColorAt(p, x);
        (void)vislab::color::presetOpacityAt(p, x);
      }
      (void)vislab::color::presetTable(p, 8);
      if (!p.categorical()) (void)vislab::tf::tfFromPreset(p, 0.0f, 1.0f);
      (void)vislab::color::presetsToJson({p});
    }
#elif VISLAB_FUZZ_KIND == 5
    for (const auto& sh : vislab::glsl::parseShadertoyJson(text, "fuzz"))
      for (const auto& p : sh.passes)
        for (const auto& in : p.inputs) (void)vislab::glsl::shadertoyBufferIndex(in.id, in.src);
#elif VISLAB_FUZZ_KIND == 6
    // The include resolver over a tiny in-memory tree whose files are slices of the input.
    const size_t cut = size / 2;
    const std::string a = text.substr(0, cut), b = text.substr(cut);
    const auto reader = [&](const std::string& p) -> std::optional<std::string> {
      if (p == "shaders/a.frag") return a;
      if (p == "shaders/lib/b.glsl" || p == "shaders/b.glsl") return b;
      return std::nullopt;
    };
    const auto src = vislab::glsl::assemble("shaders/a.frag", "shaders", "#define X 1", reader);
    (void)vislab::glsl::translateLog("0:3(1): error: x\n" + text.substr(0, 64), src);
    (void)vislab::glsl::parseAnnotations(src.text);
    (void)vislab::glsl::applyToggles(src.text, {{"A", false}});
    (void)vislab::glsl::webglDifferences(text);
#else
    // shadertoy.com's .bin volumes: what is read is what the sizes promise, and it writes back as it was read.
    const auto v = vislab::io::parseShadertoyVolume(std::vector<uint8_t>(data, data + size), "fuzz");
    const size_t n = static_cast<size_t>(v.dims.x) * v.dims.y * v.dims.z * static_cast<size_t>(v.channels);
    if ((v.isFloat ? v.floats.size() : v.bytes.size()) != n) __builtin_trap();
    (void)vislab::io::shadertoyVolumeBytes(v);
#endif
  } catch (const vislab::Error&) {
  }
  return 0;
}
