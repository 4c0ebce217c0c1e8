// The lab's model without a window: the clock, the 2D pipeline's derived values, undo, sessions, files.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "model/lab_model.h"
#include "settings/session.h"
#include "vislab/util/error.h"

using namespace vislab;
using namespace vislab::app;

namespace {
std::string tmpFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST_CASE("model: the clock owes steps at the set rate, at most 8 a frame, none while paused") {
  LabModel m;
  m.state.simulation.stepsPerSecond = 60.0f;
  m.simulate(1.0 / 30.0);  // 2 steps owed (up to rounding of the accumulator)
  CHECK(m.solver.steps() >= 1);
  CHECK(m.solver.steps() <= 2);
  const long before = m.solver.steps();
  m.simulate(10.0);  // 600 owed: a slow frame never snowballs
  CHECK(m.solver.steps() - before == 8);
  m.state.simulation.running = false;
  m.simulate(1.0);
  CHECK(m.solver.steps() - before == 8);
}

TEST_CASE("model: the effective colour and isoline ranges are frame state; the settings keep the user's") {
  LabModel m;
  for (int i = 0; i < 40; ++i) m.simulate(1.0 / 60.0);  // some smoke
  m.state.a().colormap.autoRange = true;
  m.state.a().colormap.mapping.clampMin = -5.0f;  // the user's manual range, kept for when auto goes off
  m.state.a().colormap.mapping.clampMax = 5.0f;
  m.state.a().isolines.enabled = true;
  m.state.a().isolines.useColormapRange = true;
  m.state.a().isolines.count = 3;
  m.updateFields();
  const FieldFrame& f = m.frames[0];
  CHECK(f.mapping.clampMin == f.shownRange.min);
  CHECK(f.mapping.clampMax == doctest::Approx(std::max(f.shownRange.max, f.shownRange.min + 1e-6f)));
  CHECK(f.isolineRange.min == f.mapping.clampMin);
  CHECK(f.isolineRange.max == f.mapping.clampMax);
  CHECK(f.isoLevels.size() == 3);
  CHECK(m.state.a().colormap.mapping.clampMin == -5.0f);  // not overwritten
  CHECK(m.state.a().isolines.rangeMin == 0.0f);
  // Quantization forces [0, 2^bits - 1] whatever auto says.
  m.state.a().preprocessing.quantize = true;
  m.state.a().preprocessing.bits = 2;
  m.updateFields();
  CHECK(m.frames[0].rangeForced);
  CHECK(m.frames[0].mapping.clampMin == 0.0f);
  CHECK(m.frames[0].mapping.clampMax == 3.0f);
  // Auto off: the user's range.
  m.state.a().preprocessing.quantize = false;
  m.state.a().colormap.autoRange = false;
  m.updateFields();
  CHECK(m.frames[0].mapping.clampMin == -5.0f);
  CHECK(m.frames[0].mapping.clampMax == 5.0f);
}

TEST_CASE("model: B's pipeline runs only while comparing, with B's settings") {
  LabModel m;
  m.state.b().preprocessing.quantize = true;
  m.state.b().preprocessing.bits = 1;
  m.updateFields();
  CHECK(m.frames[1].shown.empty());
  m.state.compare.enabled = true;
  m.updateFields();
  CHECK(!m.frames[1].shown.empty());
  CHECK(m.frames[1].mapping.clampMax == 1.0f);
  CHECK(&m.state.side(Side::B) == &m.state.sides[1]);
  CHECK(&m.state.side(Side::A) == &m.state.sides[0]);
}

TEST_CASE("model: undo and redo restore settings, not the clock") {
  LabModel m;
  m.recordEdit();
  m.state.a().raycaster.render.step = 0.5f;
  m.recordEdit();
  m.state.a().raycaster.render.step = 0.25f;
  m.recordEdit();
  m.shadertoyTime = 7.0f;
  m.recordEdit();  // the clock is frame state: no edit
  m.undo();
  CHECK(m.state.a().raycaster.render.step == 0.5f);
  CHECK(m.shadertoyTime == 7.0f);
  m.undo();
  CHECK(m.state.a().raycaster.render.step == 1.0f);
  m.redo();
  m.redo();
  CHECK(m.state.a().raycaster.render.step == 0.25f);
}

TEST_CASE("model: the ShaderToy clock is frame state: a session sets it, a saved session holds it") {
  LabModel m;
  m.openSession(tmpFile("vislab_model_time.json", R"({"shadertoy": {"time": 1.5, "paused": false}})"));
  CHECK(m.shadertoyTime == 1.5f);
  m.advance(0.25);
  CHECK(m.shadertoyTime == 1.75f);
  CHECK(m.state.a().shadertoy.time == 1.5f);  // the settings keep what the session said
  CHECK(m.stateToSave().a().shadertoy.time == 1.75f);
  m.state.a().shadertoy.paused = true;
  m.advance(0.25);
  CHECK(m.shadertoyTime == 1.75f);
}

TEST_CASE("model: one way to open a session; a bad one leaves the state alone") {
  LabModel m;
  m.state.a().raycaster.render.step = 0.5f;
  CHECK_THROWS_AS(m.openSession(tmpFile("vislab_model_bad.json", "{not json")), Error);
  CHECK(m.state.a().raycaster.render.step == 0.5f);
  const auto path = tmpFile("vislab_model_ok.json", R"({"view": "volume", "raycaster": {"step": 99, "nope": 1}})");
  m.openSession(path);
  CHECK(m.state.view == ViewKind::Volume);
  CHECK(m.state.a().raycaster.render.step == 16.0f);  // clamped
  CHECK(m.message.find("opened ") == 0);
  CHECK(m.message.find("2 warnings") != std::string::npos);
}

TEST_CASE("model: opened files by kind") {
  CHECK(fileKind("a/b.json") == FileKind::Session);
  CHECK(fileKind("x.glsl") == FileKind::Shader);
  CHECK(fileKind("x.frag") == FileKind::Shader);
  CHECK(fileKind("head.nii.gz") == FileKind::Volume);
  LabModel m;
  m.openFile("shaders/shadertoy/lighting.glsl");
  CHECK(m.state.view == ViewKind::ShaderToy);
  CHECK(m.state.a().shadertoy.file == "shaders/shadertoy/lighting.glsl");
  m.openFile("builtin:shepp-logan");
  CHECK(m.state.view == ViewKind::Volume);
  CHECK(m.state.a().raycaster.volume == "builtin:shepp-logan");
}

TEST_CASE("model: R resets the shown view's camera to the struct's defaults") {
  LabModel m;
  m.state.view = ViewKind::Volume;
  m.state.a().raycaster.azimuth = 123.0f;
  m.state.a().raycaster.zoom = 3.0f;
  m.state.a().raycaster.cameraPosition = {1, 2, 3};  // a ParaView-style camera is cleared too
  m.state.a().raycaster.clipFar = 50.0f;
  m.resetCamera();
  CHECK(m.state.a().raycaster.azimuth == RaycasterSettings{}.azimuth);
  CHECK(m.state.a().raycaster.zoom == RaycasterSettings{}.zoom);
  CHECK(m.state.a().raycaster.cameraPosition == m.state.a().raycaster.focalPoint);  // the orbit camera again
  CHECK(m.state.a().raycaster.clipFar == 0.0f);
}

#include "model/setting_bindings.h"

TEST_CASE("model: @setting uniforms and defines follow the render settings") {
  const auto as = vislab::glsl::parseAnnotations(
      "uniform int technique; // @setting mode composite mip average\n"
      "uniform float k; // @setting ambient\n"
      "uniform vec3 light; // @setting lightDirection\n"
      "#define CENTRAL // @setting gradientScheme central\n"
      "#define LIT // @setting shading phong gooch\n"
      "#define JIT // @setting jitter\n"
      "#define MINE // @toggle\n");
  REQUIRE(as.size() == 7);
  CHECK(as[0].kind == vislab::glsl::AnnotationKind::Setting);
  CHECK(as[0].setting == "mode");
  CHECK(as[3].type == "define");
  render::RenderSettings r;
  r.mode = render::Mode::Mip;
  CHECK(settingUniform(as[0], r) == std::vector<float>{1.0f});
  r.mode = render::Mode::Iso;  // not listed: the first
  CHECK(settingUniform(as[0], r) == std::vector<float>{0.0f});
  r.material.x = 0.25f;
  CHECK(settingUniform(as[1], r) == std::vector<float>{0.25f});
  CHECK(settingUniform(as[2], r) == std::vector<float>{1.0f, -1.0f, -1.0f});
  CHECK(settingDefined(as[3], r));
  r.gradientScheme = vislab::volume::GradientScheme::Intermediate;
  CHECK(!settingDefined(as[3], r));
  CHECK(!settingDefined(as[4], r));  // shading none
  r.shading = render::Shading::Gooch;
  CHECK(settingDefined(as[4], r));
  CHECK(!settingDefined(as[5], r));
  const auto t = shaderToggles(as, {{"MINE", false}}, r);
  CHECK(t.at("MINE") == false);
  CHECK(t.at("LIT") == true);
  CHECK(t.at("CENTRAL") == false);
  // applyToggles switches @setting defines as it does @toggle ones.
  const std::string text = vislab::glsl::applyToggles("#define CENTRAL // @setting gradientScheme central\n", t);
  CHECK(text.rfind("// (off) ", 0) == 0);
  vislab::glsl::Annotation unknown = as[1];
  unknown.setting = "noSuchRow";
  CHECK(settingUniform(unknown, r).empty());
  // A session key whose elements are rows: the elements in order, at most four (gooch has five).
  vislab::glsl::Annotation array = as[1];
  array.setting = "material";
  r.material = {0.5f, 0.25f, 0.75f, 40.0f};
  CHECK(settingUniform(array, r) == std::vector<float>{0.5f, 0.25f, 0.75f, 40.0f});
  array.setting = "gooch";
  r.goochBlue = 0.1f;
  r.goochYellow = 0.2f;
  r.goochAlpha = 0.3f;
  r.goochBeta = 0.4f;
  CHECK(settingUniform(array, r) == std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f});
}

TEST_CASE("model: streamlines coloured or tapered by speed carry |v| at every point, by bilinear interpolation") {
  LabModel m;
  m.state.a().vectors.streamlines = true;
  m.simulate(0.5);  // the demo stirring moves the fluid
  m.updateFields();
  CHECK(m.frames[0].streamlineSpeeds.empty());  // neither option: nothing computed
  m.state.a().vectors.speedColor = true;
  m.updateFields();
  const FieldFrame& f = m.frames[0];
  REQUIRE(!f.streamlineSegments.empty());
  REQUIRE(f.streamlineSpeeds.size() == f.streamlineSegments.size());
  const auto& vx = m.solver.velocityX();
  const auto& vy = m.solver.velocityY();
  auto at = [&](const field::ScalarGrid& g, glm::vec2 p) {  // bilinear between cell centres, wrapping around
    const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
    const float tx = p.x - x0, ty = p.y - y0;
    return (1 - tx) * (1 - ty) * g.atWrap(x0, y0) + tx * (1 - ty) * g.atWrap(x0 + 1, y0) +
           (1 - tx) * ty * g.atWrap(x0, y0 + 1) + tx * ty * g.atWrap(x0 + 1, y0 + 1);
  };
  for (size_t i = 0; i < f.streamlineSegments.size(); i += 7) {
    const glm::vec2 p = f.streamlineSegments[i];
    const float speed = std::hypot(at(vx, p), at(vy, p));
    CHECK(f.streamlineSpeeds[i] == doctest::Approx(speed).epsilon(1e-4).scale(f.maxSpeed));
    CHECK(f.streamlineSpeeds[i] <= f.maxSpeed * 1.0001f);
  }
}

TEST_CASE("model: a rake's seeds are evenly spaced between its ends; clicked points are the seeds; both round-trip") {
  LabModel m;
  VectorSettings& v = m.state.a().vectors;
  v.streamlines = true;
  v.bothDirections = false;
  v.seeding = SeedMode::Rake;
  v.rakeX0 = 10, v.rakeY0 = 20, v.rakeX1 = 40, v.rakeY1 = 50;
  v.rakeSeeds = 4;  // (10, 20), (20, 30), (30, 40), (40, 50)
  m.simulate(0.5);
  m.updateFields();
  const auto& lines = m.frames[0].streamlines;
  REQUIRE(lines.size() == 4);
  for (int k = 0; k < 4; ++k) {
    CHECK(lines[k].seed.x == doctest::Approx(10 + 10 * k));
    CHECK(lines[k].seed.y == doctest::Approx(20 + 10 * k));
  }
  v.seeding = SeedMode::Points;
  v.seedPoints = {{5.5f, 6.5f}, {30, 31}};
  m.updateFields();
  REQUIRE(m.frames[0].streamlines.size() == 2);
  CHECK(m.frames[0].streamlines[1].seed.x == doctest::Approx(30));
  const std::string path = (std::filesystem::temp_directory_path() / "vislab_seeds.json").string();
  saveSession(path, m.state);
  std::vector<std::string> warnings;
  AppState back;
  loadSession(path, back, warnings);
  CHECK(warnings.empty());
  CHECK(back.a().vectors.seeding == SeedMode::Points);
  REQUIRE(back.a().vectors.seedPoints.size() == 2);
  CHECK(back.a().vectors.seedPoints[0].y == doctest::Approx(6.5f));
  CHECK(back.a().vectors.rakeX1 == doctest::Approx(40));
}

TEST_CASE(
    "model: the animated LIC's phase follows the lab's clock: speed x t cells downstream, the simulation paused") {
  LabModel m;
  for (int i = 0; i < 30; ++i) m.advance(1.0 / 60.0);  // some flow
  m.state.simulation.running = false;                  // the field stays; only the clock moves
  VectorSettings& s = m.state.a().vectors;
  s.lic = true;
  s.licAnimate = true;
  s.licRipple = 8.0f;
  s.licSpeed = 4.0f;
  m.advance(0.5);
  const field::ScalarGrid first = m.frames[0].lic;
  // The same picture from the core: phase 2 pi frac(speed t / ripple) for the clock t the model has reached.
  vector::LicOptions o;
  o.length = s.licLength;
  o.ripple = 8.0f;
  o.phase = static_cast<float>(2.0 * 3.141592653589793 * std::fmod(4.0 * m.clock / 8.0, 1.0));
  CHECK(vector::lineIntegralConvolution(m.frames[0].velocity, o).data == first.data);
  m.advance(0.25);  // one cell downstream: another picture
  CHECK(m.frames[0].lic.data != first.data);
  m.advance(1.75);  // two seconds on, eight cells: one wavelength, the first picture again (up to the phase's floats)
  double worst = 0.0;
  for (size_t i = 0; i < first.data.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(m.frames[0].lic.data[i] - first.data[i])));
  CHECK(worst < 1e-4);
  s.licAnimate = false;  // still: the box kernel, whatever the clock
  m.advance(0.3);
  const field::ScalarGrid still = m.frames[0].lic;
  m.advance(0.3);
  CHECK(m.frames[0].lic.data == still.data);
}

TEST_CASE("model: a volume the user opens takes the iso value of its range's middle; a session's iso stays") {
  LabModel m;
  m.state.a().raycaster.render.isoValue = 0.5f;
  m.openFile("/data/head.nii.gz");                  // as File > Open or a drop
  m.volumeLoaded("/data/other.nii", 0.0f, 100.0f);  // another load finishing: not this one
  CHECK(m.state.a().raycaster.render.isoValue == 0.5f);
  m.volumeLoaded("/data/head.nii.gz", 0.0f, 254.0f);  // the MRI head's range: 127, not the 0.5 of [0, 1]
  CHECK(m.state.a().raycaster.render.isoValue == 127.0f);
  // Once: a later change of the iso value (the user's, or a session's) is kept when the same volume reloads.
  m.state.a().raycaster.render.isoValue = 80.0f;
  m.volumeLoaded("/data/head.nii.gz", 0.0f, 254.0f);
  CHECK(m.state.a().raycaster.render.isoValue == 80.0f);
}
