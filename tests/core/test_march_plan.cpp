// One skipping decision for the CPU ray caster, its packets and the GPU variant.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "vislab/render/march_plan.h"
#include "vislab/render/raycaster.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/builtin.h"

namespace r = vislab::render;
namespace tf = vislab::tf;

namespace {
// A TF transparent below half the range, opaque above: it has a leading transparent run.
tf::TfTable runTf() {
  return tf::makeTable(tf::TransferFunction1D({{0.0f, {1, 1, 1, 0}}, {0.5f, {1, 1, 1, 0}}, {1.0f, {1, 1, 1, 1}}}), 0.0f,
                       1.0f);
}
tf::TfTable opaqueTf() {
  return tf::makeTable(tf::TransferFunction1D({{0.0f, {1, 1, 1, 0.5f}}, {1.0f, {1, 1, 1, 1}}}), 0.0f, 1.0f);
}
}  // namespace

TEST_CASE("march plan: MIP jumps by the bound; compositing only with a leading transparent run") {
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  auto p = r::planSkipping(s, opaqueTf(), true, true);
  CHECK(p.boundJump);
  CHECK(!p.brickSkip);
  p = r::planSkipping(s, opaqueTf(), false, true);  // no bound volume: the bricks
  CHECK(!p.boundJump);
  CHECK(p.brickSkip);
  s.mode = r::Mode::Composite;
  CHECK(r::planSkipping(s, runTf(), true, true).boundJump);
  p = r::planSkipping(s, opaqueTf(), true, true);
  CHECK(!p.boundJump);
  CHECK(p.brickSkip);
  s.interpolation = vislab::volume::Interpolation::Cubic;  // the bound covers trilinear samples only
  CHECK(!r::planSkipping(s, runTf(), true, true).boundJump);
  s.interpolation = vislab::volume::Interpolation::Linear;
  s.emptySpaceSkipping = false;
  p = r::planSkipping(s, runTf(), true, true);
  CHECK(!p.boundJump);
  CHECK(!p.brickSkip);
  s.emptySpaceSkipping = true;
  for (auto m : {r::Mode::Slicer, r::Mode::Average, r::Mode::Iso, r::Mode::Tf2d, r::Mode::Mida}) {
    s.mode = m;
    p = r::planSkipping(s, runTf(), true, true);
    CHECK(!p.boundJump);
    CHECK(!p.brickSkip);
    CHECK(!r::usesBoundVolume(m));
  }
}

TEST_CASE("march plan: the GPU variant's defines follow the plan") {
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  r::MarchPlan p;
  p.boundJump = true;
  std::string d = r::gpuDefines(s, p, false);
  CHECK(d.find("#define MODE 1\n") != std::string::npos);
  CHECK(d.find("#define BOUND_SKIP 1") != std::string::npos);
  CHECK(d.find("SKIP_BRICKS") == std::string::npos);
  CHECK(d.find("CORRECT_OPACITY") == std::string::npos);
  p = {};
  p.brickSkip = true;
  s.step = 0.5f;
  s.aoStrength = 0.5f;
  d = r::gpuDefines(s, p, true);
  CHECK(d.find("#define SKIP_BRICKS 1") != std::string::npos);
  CHECK(d.find("#define CORRECT_OPACITY 1") != std::string::npos);
  CHECK(d.find("#define AMBIENT 1") != std::string::npos);
  CHECK(r::gpuDefines(s, p, false).find("AMBIENT") == std::string::npos);  // no occlusion grid uploaded
}

TEST_CASE("march plan: the CPU plan sees the scene's helpers and the packets") {
  const auto v = vislab::volume::makeBuiltin("ct-phantom", 32);
  const auto bound = vislab::volume::boundGrid(v);
  r::BrickGrid bricks = r::buildBricks(v);
  r::Scene sc;
  sc.volume = &v;
  sc.tf = tf::makeTable(tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue), v.minValue, v.maxValue);
  r::classifyBricks(bricks, sc.tf);
  sc.bricks = &bricks;
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  CHECK(r::planMarch(sc, s).brickSkip);
  sc.skipBound = &bound;
  const auto p = r::planMarch(sc, s);
  CHECK(p.boundJump);
  CHECK(!p.compositePackets);
  s.boundaryK = 1.0f;  // a term the packets do not implement
  CHECK(!r::planMarch(sc, s).mipPackets);
}

TEST_CASE("march plan: shaders/lib/enums.glsl holds the core's enums") {
  std::ifstream in(std::string(VISLAB_SOURCE_DIR) + "/shaders/lib/enums.glsl");
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string expected = r::glslEnumConstants();
  INFO("expected in shaders/lib/enums.glsl:\n" << expected);
  CHECK(text.str().find(expected) != std::string::npos);
  CHECK(expected.find("#define MODE_MIDA 6\n") != std::string::npos);
  CHECK(expected.find("#define SHADING_GOOCH 2\n") != std::string::npos);
  CHECK(expected.find("#define INTERPOLATION_CUBIC 2\n") != std::string::npos);
}
