// The GL layer under a real (hidden) OpenGL 3.3 core context: every shader of shaders/ builds, includes
// map errors to file:line, and a broken edit keeps the last good program drawing.
#include <doctest/doctest.h>

#include "vislab/glsl/annotations.h"

#include "gl/gl.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/shader_watcher.h"

namespace fs = std::filesystem;
using namespace vislab::gl;

namespace {
// One hidden window and context for the whole test run.
struct Context {
  GLFWwindow* w = nullptr;
  Context() {
    if (!glfwInit()) return;
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
    w = glfwCreateWindow(64, 64, "test", nullptr, nullptr);
    if (!w) return;
    glfwMakeContextCurrent(w);
    if (!gladLoadGL(glfwGetProcAddress)) w = nullptr;
  }
};
Context& context() {
  static Context c;
  return c;
}

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Renders p as a fullscreen pass into an 8x8 target and returns the centre pixel.
std::array<int, 4> renderCentre(const Program& p) {
  static FullscreenPass* pass = new FullscreenPass;
  Framebuffer fb;
  fb.resize(8, 8);
  fb.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  p.use();
  pass->draw();
  const auto px = fb.readRgba();
  const size_t i = (4 * 8 + 4) * 4;
  return {px[i], px[i + 1], px[i + 2], px[i + 3]};
}

const char* kVert =
    "#version 330 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);\n"
    "gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
std::string frag(const std::string& colour) {
  return "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(" + colour + ");\n}\n";
}
}  // namespace

TEST_CASE("an OpenGL 3.3 core context is available") {
  REQUIRE(context().w != nullptr);
  CHECK(GLAD_GL_VERSION_3_3);
}

TEST_CASE("every shader in shaders/ compiles and links") {
  REQUIRE(context().w != nullptr);
  const fs::path root = VISLAB_SOURCE_DIR;
  int built = 0;
  const auto prolog = fileReaderUnder(root.string())("shaders/shadertoy_prolog.glsl");
  REQUIRE(prolog.has_value());
  for (const auto& e : fs::recursive_directory_iterator(root / "shaders")) {
    const std::string rel = fs::relative(e.path(), root).generic_string();
    const std::string ext = e.path().extension().string();
    std::vector<ShaderStage> stages;
    std::string pro;
    if (ext == ".frag") {
      fs::path vert = e.path();
      vert.replace_extension(".vert");
      stages = {
          {GL_VERTEX_SHADER, fs::exists(vert) ? fs::relative(vert, root).generic_string() : "shaders/fullscreen.vert"},
          {GL_FRAGMENT_SHADER, rel}};
    } else if (ext == ".glsl" && rel.rfind("shaders/shadertoy/", 0) == 0) {
      stages = {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, rel}};
      pro = *prolog;
      // A shader that asks for a volume channel ("// @iChannelN volume") gets a sampler3D there, a cube map
      // ("cubemap", "cubeA") a samplerCube, as in the lab; a mainCubemap() file is built as a Cube A pass.
      const std::string text = *fileReaderUnder(root.string())(rel);
      for (const auto& [k, source] : vislab::glsl::parseChannelHints(text)) {
        const char* type = source == "volume" ? "sampler3D" : source.rfind("cube", 0) == 0 ? "samplerCube" : nullptr;
        if (!type) continue;
        const std::string from = "uniform sampler2D iChannel" + std::to_string(k) + ";";
        pro.replace(pro.find(from), from.size(),
                    std::string("uniform ") + type + " iChannel" + std::to_string(k) + ";");
      }
      if (text.find("void mainCubemap(") != std::string::npos)
        pro.insert(pro.find('\n') + 1, "#define VISLAB_CUBEMAP\n");
    } else {
      continue;  // libraries (shaders/lib) are built through the programs that include them; .vert with .frag
    }
    Program p(rel, root.string(), stages, pro);
    INFO(rel);
    CHECK_MESSAGE(p.rebuild(), p.error());
    ++built;
  }
  CHECK(built >= 4);
}

TEST_CASE("a vertex prolog reaches the vertex stage; every height plot variant builds") {
  REQUIRE(context().w != nullptr);
  const fs::path root = fs::temp_directory_path() / "vislab_test_vprolog";
  fs::remove_all(root);
  // The quad moves off screen when the vertex stage sees AWAY.
  writeFile(root / "shaders/t.vert",
            "#version 330 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);\n"
            "gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n#ifdef AWAY\ngl_Position.x += 10.0;\n#endif\n}\n");
  writeFile(root / "shaders/t.frag", frag("1.0, 0.0, 0.0, 1.0"));
  Program p("vprolog", root.string(), {{GL_VERTEX_SHADER, "shaders/t.vert"}, {GL_FRAGMENT_SHADER, "shaders/t.frag"}});
  REQUIRE(p.rebuild());
  CHECK(renderCentre(p)[0] == 255);
  REQUIRE(p.setProlog("", "#define AWAY 1\n"));
  CHECK(renderCentre(p)[0] == 0);
  REQUIRE(p.setProlog("#define AWAY 1\n", ""));  // the fragment prolog alone leaves the vertex stage as it was
  CHECK(renderCentre(p)[0] == 255);
  fs::remove_all(root);
  // The lab's height plot programs: each colour mode with and without Gouraud shading, and the lines' variant.
  Program hp("heightplot", VISLAB_SOURCE_DIR,
             {{GL_VERTEX_SHADER, "shaders/heightplot.vert"}, {GL_FRAGMENT_SHADER, "shaders/heightplot.frag"}});
  for (int mode = 0; mode < 3; ++mode)
    for (const char* gouraud : {"", "#define GOURAUD 1\n"}) {
      const std::string v = "#define COLOR_MODE " + std::to_string(mode) + "\n" + gouraud;
      CHECK_MESSAGE(hp.setProlog("#define COLORMAP_LINEAR 1\n" + v, v), hp.error());
    }
  CHECK_MESSAGE(hp.setProlog("#define SOLID 1\n", "#define SOLID 1\n"), hp.error());
}

TEST_CASE("a broken edit reports file:line and the last good program keeps drawing") {
  REQUIRE(context().w != nullptr);
  const fs::path root = fs::temp_directory_path() / "vislab_test_reload";
  fs::remove_all(root);
  writeFile(root / "shaders/t.vert", kVert);
  writeFile(root / "shaders/t.frag", frag("1.0, 0.0, 0.0, 1.0"));
  Program p("t", root.string(), {{GL_VERTEX_SHADER, "shaders/t.vert"}, {GL_FRAGMENT_SHADER, "shaders/t.frag"}});
  ShaderWatcher watcher(0.0);
  watcher.watch(&p, 0.0);
  REQUIRE(p.valid());
  CHECK(renderCentre(p)[0] == 255);

  // Line 4 now has an undeclared name; the file size changes so the watcher sees it within one poll.
  writeFile(root / "shaders/t.frag",
            "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(undeclaredThing);\n}\n");
  CHECK(watcher.poll(1.0) == 1);
  REQUIRE_FALSE(watcher.log().empty());
  const auto& entry = watcher.log().back();
  CHECK_FALSE(entry.ok);
  CHECK_MESSAGE(entry.message.find("shaders/t.frag:4:") != std::string::npos, entry.message);
  CHECK(p.valid());                  // the old program is kept
  CHECK(renderCentre(p)[0] == 255);  // and still draws red

  // A touch without a content change is no rebuild; a fix rebuilds and draws green.
  CHECK(watcher.poll(2.0) == 0);
  writeFile(root / "shaders/t.frag", frag("0.0, 1.0, 0.0, 1.0"));
  CHECK(watcher.poll(3.0) == 1);
  CHECK(watcher.log().back().ok);
  CHECK(renderCentre(p)[1] == 255);
  CHECK(renderCentre(p)[0] == 0);
  fs::remove_all(root);
}

TEST_CASE("an error inside an included file names that file and its line") {
  REQUIRE(context().w != nullptr);
  const fs::path root = fs::temp_directory_path() / "vislab_test_include";
  fs::remove_all(root);
  writeFile(root / "shaders/t.vert", kVert);
  writeFile(root / "shaders/lib/colour.glsl", "vec4 colour() {\n  return vec4(1.0, 1.0, 0.0, 1.0);\n}\n");
  writeFile(root / "shaders/t.frag",
            "#version 330 core\n#include \"lib/colour.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
  Program p("inc", root.string(), {{GL_VERTEX_SHADER, "shaders/t.vert"}, {GL_FRAGMENT_SHADER, "shaders/t.frag"}});
  ShaderWatcher watcher(0.0);
  watcher.watch(&p, 0.0);
  REQUIRE(p.valid());
  CHECK(renderCentre(p)[1] == 255);
  // The watcher follows the include too.
  writeFile(root / "shaders/lib/colour.glsl", "vec4 colour() {\n  return vec4(1.0, 1.0, 0.0, 1.0)\n}\n");
  CHECK(watcher.poll(1.0) == 1);
  CHECK_MESSAGE(watcher.log().back().message.find("shaders/lib/colour.glsl:") != std::string::npos,
                watcher.log().back().message);
  CHECK(renderCentre(p)[1] == 255);
  fs::remove_all(root);
}

#include "views/gpu_raycaster.h"
#include "vislab/render/settings_fields.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/builtin.h"

namespace {
// The CT phantom at 48 voxels placed by `geo`, with its gradients: uploaded to a GPU ray caster, and the CPU's scene
// over the same voxels (its TF left to the test).
struct PhantomScene {
  vislab::volume::Volume v;
  vislab::volume::GradientVolume g;
  vislab::app::GpuRaycaster gpu{VISLAB_SOURCE_DIR};
  vislab::render::Scene sc;
  explicit PhantomScene(const vislab::volume::Geometry& geo = {}) : v(vislab::volume::makeBuiltin("ct-phantom", 48)) {
    REQUIRE(context().w != nullptr);
    v.geometry = geo;
    g = vislab::volume::computeGradients(v);
    REQUIRE_MESSAGE(gpu.program().rebuild(), gpu.program().error());
    gpu.setVolume(v, g);
    sc.volume = &v;
    sc.gradients = &g;
  }
};

// The GPU-vs-CPU agreement in every mode for the CT phantom placed by `geo`.
void checkEveryModeAgrees(const vislab::volume::Geometry& geo) {
  namespace r = vislab::render;
  PhantomScene ph(geo);
  const auto& v = ph.v;
  const auto& g = ph.g;
  auto& gpu = ph.gpu;
  r::Scene& sc = ph.sc;
  const vislab::tf::TransferFunction1D tf1(
      {{0, {0, 0, 0, 0}}, {800, {0.9f, 0.5f, 0.3f, 0.02f}}, {1500, {1, 1, 0.9f, 0.2f}}, {3000, {1, 1, 1, 0.9f}}});
  sc.tf = vislab::tf::makeTable(tf1, v.minValue, v.maxValue);
  sc.tf2d.widgets = {vislab::tf::Widget2D{1800, 900, {1, 0.9f, 0.8f, 0.7f}}};
  const r::BrickGrid bricksBase = r::buildBricks(v);
  // The extensions' inputs: the second derivative (third TF axis) and an occlusion grid of the 1D TF.
  const auto second = vislab::volume::computeSecondDerivative(g);
  const auto occlusion = r::computeOcclusion(v.dims, r::voxelOpacity(v, sc.tf), 4.0f, 12, 0, &g);
  gpu.setVolume(v, g, &second, 1, false);  // the bricks skip; cases 13 and 14 the bound
  gpu.setOcclusion(&occlusion, 1);
  const int w = 96, h = 96;
  for (int m = 0; m < 16; ++m) {
    r::RenderSettings s;
    s.mode = static_cast<r::Mode>(m % r::modeNames().count());  // every mode, then the variants below
    if (m == 8) s.mode = r::Mode::Composite;
    if (m == 8) {  // composite with volume illustration
      s.mode = r::Mode::Composite;
      s.boundaryK = 4.0f;
      s.silhouetteK = 2.0f;
      s.depthCueK = 0.6f;
    }
    if (m == 7) {  // composite again, cut open by the crop box and a clipping plane
      s.mode = r::Mode::Composite;
      s.cropMin = {0.1f, 0.0f, 0.2f};
      s.cropMax = {0.9f, 0.8f, 1.0f};
      s.clip = true;
      s.clipNormal = {1.0f, 1.0f, 0.0f};
      s.clipOffset = 3.0f;
    }
    s.isoValue = 1000.0f;
    s.shading = (s.mode == r::Mode::Iso || s.mode == r::Mode::Composite) ? r::Shading::Phong : r::Shading::None;
    s.midaGamma = 0.0f;
    sc.second = nullptr;
    sc.occlusion = nullptr;
    if (m == 9 || m == 10) {  // Gooch with its parameters and silhouettes, and ambient occlusion
      s.mode = m == 9 ? r::Mode::Iso : r::Mode::Composite;
      s.shading = r::Shading::Gooch;
      s.goochBlue = 0.7f, s.goochYellow = 0.4f, s.goochAlpha = 0.3f, s.goochBeta = 0.6f, s.goochEdge = 0.3f;
      s.aoStrength = 0.8f;
      sc.occlusion = &occlusion;
    }
    if (m == 11) {  // the 2D TF with a band on the third axis
      s.mode = r::Mode::Tf2d;
      sc.second = &second;
      sc.tf2d.widgets[0].secondLo = -0.05f;
      sc.tf2d.widgets[0].secondHi = 0.3f;
    }
    if (m == 12) {  // MIDA half way to MIP
      s.mode = r::Mode::Mida;
      s.midaGamma = 0.5f;
    }
    if (m == 13 || m == 14) {  // MIP, then shaded compositing, jumping ahead with the bound (BOUND_SKIP)
      s.mode = m == 13 ? r::Mode::Mip : r::Mode::Composite;
      s.shading = m == 13 ? r::Shading::None : r::Shading::Phong;
      gpu.setVolume(v, g, &second, 1, true);
    }
    if (m == 15) {  // Blinn-Phong compositing with a fixed light
      s.mode = r::Mode::Composite;
      s.shading = r::Shading::BlinnPhong;
      s.material = {0.3f, 0.6f, 0.5f, 30.0f};
      s.lightAtEye = false;
      s.lightDirection = {1.0f, -1.0f, -1.0f};
    }
    r::BrickGrid bricks = bricksBase;
    r::classifyBricks(bricks, sc.tf);
    sc.bricks = &bricks;
    gpu.setBricks(&bricks, static_cast<unsigned>(m + 1));  // both skip empty space the same way
    const auto cam = r::cameraFromAngles(v.geometry, v.dims, 30, 20, 1.0f, false, w, h);
    r::Image cpu, gpuImg;
    r::renderImage(sc, s, cam, w, h, cpu);
    REQUIRE(gpu.render(s, cam, sc.tf, sc.tf2d, w, h));
    gpuImg = gpu.readImage();
    if (m >= 13) {  // skipping is exact: the same picture as sampling every step
      s.emptySpaceSkipping = false;
      REQUIRE(gpu.render(s, cam, sc.tf, sc.tf2d, w, h));
      const auto all = gpu.readImage();
      float most = 0;
      for (size_t i = 0; i < all.pixels.size(); ++i)
        for (int k = 0; k < 3; ++k) most = std::max(most, std::fabs(all.pixels[i][k] - gpuImg.pixels[i][k]));
      CHECK(most <= 1.0f / 255.0f);
    }
    // Silhouette pixels: the CPU image changes by more than 0.1 to a 4-neighbour.
    double sum = 0;
    float maxOff = 0;
    size_t n = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool edge = false;
        const glm::vec4 c = glm::clamp(cpu.at(x, y), 0.0f, 1.0f);
        for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          const glm::vec4 q = glm::clamp(cpu.at(xx, yy), 0.0f, 1.0f);
          for (int k = 0; k < 3; ++k) edge = edge || std::fabs(q[k] - c[k]) > 0.1f;
        }
        for (int k = 0; k < 3; ++k) {
          const float d = std::fabs(c[k] - gpuImg.at(x, y)[k]);
          sum += d;
          ++n;
          if (!edge) maxOff = std::max(maxOff, d);
        }
      }
    sc.tf2d.widgets[0].secondLo = -1.0f;
    sc.tf2d.widgets[0].secondHi = 1.0f;
    INFO("case " << m << ", mode " << std::string(r::modeName(s.mode)));
    CHECK(sum / n <= 2.0 / 255.0);
    CHECK(maxOff <= 16.0f / 255.0f);
  }
}
}  // namespace

TEST_CASE("GPU and CPU ray casters agree for every mode (mean <= 2/255, max <= 16/255 off silhouettes)") {
  checkEveryModeAgrees(vislab::volume::Geometry{});
}

TEST_CASE("... and on an anisotropic, oblique volume (world-space rays, gradients and shading)") {
  const double a = 0.5;  // 0.9 x 0.6 x 1.4 mm voxels turned by about 29 degrees about (1, 1, 0)
  const glm::dvec3 k = glm::normalize(glm::dvec3(1, 1, 0));
  const glm::dmat3 kx(0, k.z, -k.y, -k.z, 0, k.x, k.y, -k.x, 0);
  const glm::dmat3 rot = glm::dmat3(1.0) + std::sin(a) * kx + (1 - std::cos(a)) * kx * kx;  // Rodrigues
  checkEveryModeAgrees(vislab::volume::geometryFrom({0.9, 0.6, 1.4}, rot, {-20, 5, 13}, true, "oblique"));
}

#include "vislab/render/scene_meshes.h"
#include "vislab/volume/labels.h"

TEST_CASE("meshes in the volume view: the GPU's peeled layers composite as the CPU's traced ones (2/255)") {
  namespace r = vislab::render;
  PhantomScene ph;
  const auto& v = ph.v;
  auto& gpu = ph.gpu;
  r::Scene& sc = ph.sc;
  const vislab::tf::TransferFunction1D tf1(
      {{0, {0, 0, 0, 0}}, {800, {0.9f, 0.5f, 0.3f, 0.02f}}, {3000, {1, 1, 1, 0.6f}}});
  sc.tf = vislab::tf::makeTable(tf1, v.minValue, v.maxValue);
  // Hand-placed geometry: a wall in front of the box's left half (opaque: those pixels are the wall alone) and a
  // tilted sheet through the middle of the volume, translucent in the second round.
  const glm::vec3 c = 0.5f * (glm::vec3(v.dims) - 1.0f);
  vislab::surface::Mesh wall, sheet;
  wall.vertices = {{-40, -30, -40}, {c.x - 6, -30, -40}, {c.x - 6, -30, 90}, {-40, -30, 90}};
  wall.triangles = {{0, 1, 2}, {0, 2, 3}};
  sheet.vertices = {{-20, c.y - 8, -20}, {70, c.y + 8, -20}, {70, c.y + 8, 70}, {-20, c.y - 8, 70}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const int w = 96, h = 96;
  for (int round = 0; round < 4; ++round) {
    const float sheetOpacity = round == 0 ? 1.0f : 0.5f;
    const r::SceneMeshes meshes({{&wall, {0.2f, 0.6f, 0.9f}, 1.0f}, {&sheet, {0.9f, 0.8f, 0.3f}, sheetOpacity}});
    sc.meshes = &meshes;
    gpu.setMeshes(&meshes, static_cast<unsigned>(round));
    r::RenderSettings s;
    s.mode = round == 2 ? r::Mode::Mip : r::Mode::Composite;
    s.shading = round == 3 ? r::Shading::Gooch : r::Shading::Phong;
    const auto cam = r::cameraFromView(v.dims, "+y", 0.8f, round == 3, w, h);
    r::Image cpu;
    r::renderImage(sc, s, cam, w, h, cpu);
    REQUIRE_MESSAGE(gpu.render(s, cam, sc.tf, sc.tf2d, w, h), gpu.error());
    const r::Image gp = gpu.readImage();
    // The wall's pixels (its ray meets it first): lit alike to 2/255, away from its edge. Elsewhere the volume
    // between the layers: as the volume-only comparison, mean within 2/255.
    float wallMax = 0.0f;
    double sum = 0.0;
    int wallPixels = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const r::Ray ray = cam.ray(static_cast<float>(x), static_cast<float>(y), w, h);
        r::MeshHit hit[1];
        const bool onWall = meshes.trace(ray, hit) == 1 && hit[0].mesh == 0;
        bool inner = onWall;
        for (int d = -1; d <= 1 && inner; d += 2) {  // the 4-neighbours on the wall too: not its edge
          r::MeshHit n[1];
          inner =
              meshes.trace(cam.ray(static_cast<float>(x + d), static_cast<float>(y), w, h), n) == 1 && n[0].mesh == 0 &&
              meshes.trace(cam.ray(static_cast<float>(x), static_cast<float>(y + d), w, h), n) == 1 && n[0].mesh == 0;
        }
        for (int k = 0; k < 3; ++k) {
          const float diff = std::fabs(glm::clamp(cpu.at(x, y)[k], 0.0f, 1.0f) - gp.at(x, y)[k]);
          sum += diff;
          if (inner) wallMax = std::max(wallMax, diff);
        }
        wallPixels += inner;
      }
    INFO("round " << round);
    CHECK(wallPixels > w * h / 8);
    CHECK(wallMax <= 2.0f / 255.0f);
    CHECK(sum / (3.0 * w * h) <= 2.0 / 255.0);
  }
}

TEST_CASE("a segmentation as a mask: the GPU's LABEL_MASK variant counts the samples the CPU counts") {
  namespace r = vislab::render;
  namespace vol = vislab::volume;
  PhantomScene ph;
  const auto& v = ph.v;
  auto& gpu = ph.gpu;
  r::Scene& sc = ph.sc;
  // Labels by position: 1 in the left half, 2 in the right; label 2 alone is kept.
  const auto seg = vol::makeVolume(v.dims, [&](int x, int, int) { return x < v.dims.x / 2 ? 1.0f : 2.0f; });
  const std::vector<int> two = {2};
  const vol::Volume keep = vol::labelIndices(seg, two, v);
  gpu.setLabels(&keep, nullptr, 1);
  sc.keep = &keep;
  const vislab::tf::TransferFunction1D tf1(
      {{0, {0, 0, 0, 0}}, {800, {0.9f, 0.5f, 0.3f, 0.05f}}, {3000, {1, 1, 1, 0.8f}}});
  sc.tf = vislab::tf::makeTable(tf1, v.minValue, v.maxValue);
  const int w = 80, h = 80;
  for (const r::Mode mode : {r::Mode::Composite, r::Mode::Mip, r::Mode::Iso}) {
    r::RenderSettings s;
    s.mode = mode;
    s.isoValue = 1000.0f;
    s.shading = mode == r::Mode::Mip ? r::Shading::None : r::Shading::Phong;
    const auto cam = r::cameraFromView(v.dims, "+y", 1.0f, true, w, h);
    r::Image cpu;
    r::renderImage(sc, s, cam, w, h, cpu);
    REQUIRE(gpu.render(s, cam, sc.tf, sc.tf2d, w, h));
    const r::Image gp = gpu.readImage();
    double sum = 0.0, left = 0.0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          sum += std::fabs(glm::clamp(cpu.at(x, y)[k], 0.0f, 1.0f) - gp.at(x, y)[k]);
          if (x < w / 2 - 2) left += gp.at(x, y)[k];  // the left half is label 1: nothing of it is drawn
        }
    CAPTURE(static_cast<int>(mode));
    CHECK(sum / (3.0 * w * h) <= 1.0 / 255.0);
    CHECK(left == 0.0);
  }
}

TEST_CASE("labels over the slicer: the GPU's LABEL_OVERLAY variant draws the fills and outlines the CPU draws") {
  namespace r = vislab::render;
  namespace vol = vislab::volume;
  PhantomScene ph;
  const auto& v = ph.v;
  auto& gpu = ph.gpu;
  r::Scene& sc = ph.sc;
  // Labels by position: 1 in a slab of x, 2 in a box inside it; bytes, then 16 bits (a list of 300 with them last).
  const auto seg = vol::makeVolume(v.dims, [&](int x, int y, int z) {
    const glm::ivec3 d = v.dims;
    if (x > d.x / 3 && x < d.x / 2 && y > d.y / 4 && z > d.z / 4) return 2.0f;
    return x > d.x / 4 && x < 2 * d.x / 3 ? 1.0f : 0.0f;
  });
  std::vector<int> wideList;
  for (int i = 0; i < 298; ++i) wideList.push_back(1000 + i);
  wideList.push_back(1), wideList.push_back(2);
  std::vector<int> both = {1, 2};
  // The GPU's slicer greys over the TF's range (the volume's, as in the lab), the CPU's over the volume's.
  sc.tf = vislab::tf::makeTable(vislab::tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue), v.minValue,
                                v.maxValue);
  for (const std::vector<int>* list : {&both, &wideList}) {
    const vol::Volume idx = vol::labelIndices(seg, *list, v);
    std::vector<glm::vec4> colors(list->size(), glm::vec4(0.0f));
    colors[list->size() - 2] = {0.0f, 1.0f, 0.0f, 1.0f};  // label 1 green
    colors[list->size() - 1] = {1.0f, 0.0f, 1.0f, 0.8f};  // label 2 magenta
    for (const r::LabelOverlay o : {r::LabelOverlay::Both, r::LabelOverlay::Outline}) {
      const r::SliceLabels sl{&idx, colors, o, 0.5f};
      gpu.setLabels(nullptr, &sl, list == &both ? 1 : 2);
      sc.sliceLabels = &sl;
      const int w = 96, h = 96;
      r::RenderSettings s;
      s.mode = r::Mode::Slicer;
      const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, w, h);
      r::Image cpu;
      r::renderImage(sc, s, cam, w, h, cpu);
      REQUIRE(gpu.render(s, cam, sc.tf, sc.tf2d, w, h));
      const r::Image gp = gpu.readImage();
      double sum = 0.0;
      int green = 0, magenta = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const glm::vec4 c = gp.at(x, y);
          for (int k = 0; k < 3; ++k) sum += std::fabs(glm::clamp(cpu.at(x, y)[k], 0.0f, 1.0f) - c[k]);
          green += c.y > c.x + 0.2f && c.y > c.z + 0.2f;
          magenta += c.x > c.y + 0.2f && c.z > c.y + 0.2f;
        }
      CAPTURE(list->size());
      CAPTURE(static_cast<int>(o));
      CHECK(sum / (3.0 * w * h) <= 1.0 / 255.0);
      CHECK(green > (o == r::LabelOverlay::Both ? w * h / 20 : 20));
      CHECK(magenta > 20);
    }
  }
  sc.sliceLabels = nullptr;
  gpu.setLabels(nullptr, nullptr, 3);
}

TEST_CASE("GPU: native voxels in normalised 16-bit textures render as their float copy does") {
  REQUIRE(context().w != nullptr);
  namespace r = vislab::render;
  namespace vol = vislab::volume;
  const auto phantom = vol::makeBuiltin("ct-phantom", 32);  // CT numbers + 1000: round them to integers
  const auto g = vol::computeGradients(phantom);
  vislab::app::GpuRaycaster gpu(VISLAB_SOURCE_DIR);
  REQUIRE_MESSAGE(gpu.program().rebuild(), gpu.program().error());
  auto native = [&](auto zero, float offset) {
    using T = decltype(zero);
    vol::Volume n;
    n.dims = phantom.dims;
    auto& d = n.native.emplace<vol::VoxelVector<T>>(phantom.voxelCount() + vol::kNativePadding, T{0});
    for (size_t i = 0; i < phantom.voxelCount(); ++i)
      d[i] = static_cast<T>(std::round((phantom.data[i] + offset) / (sizeof(T) == 1 ? 16.0f : 1.0f)));
    vol::updateRange(n);
    return n;
  };
  const vol::Volume cases[] = {native(uint8_t{}, 0.0f), native(uint16_t{}, 0.0f), native(int16_t{}, -1000.0f)};
  for (const vol::Volume& n : cases) {
    const vol::Volume f = vol::withFloatVoxels(n);
    r::RenderSettings s;
    s.mode = r::Mode::Mip;
    const auto table = vislab::tf::makeTable(vislab::tf::TransferFunction1D::courseDefault(f.minValue, f.maxValue),
                                             f.minValue, f.maxValue);
    const auto cam = r::cameraFromAngles(f.geometry, f.dims, 30, 20, 1.0f, false, 64, 64);
    r::Image img[2];
    for (int k = 0; k < 2; ++k) {
      gpu.setVolume(k ? n : f, g, nullptr, static_cast<unsigned>(k), false);
      REQUIRE(gpu.render(s, cam, table, {}, 64, 64));
      img[k] = gpu.readImage();
    }
    float most = 0, lit = 0;
    for (size_t i = 0; i < img[0].pixels.size(); ++i) {
      most = std::max(most, std::fabs(img[0].pixels[i].x - img[1].pixels[i].x));
      lit = std::max(lit, img[0].pixels[i].x);
    }
    INFO(n.bytesPerVoxel() << " bytes, min " << n.minValue);
    CHECK(lit > 0.5f);
    CHECK(most <= 1.0f / 255.0f);
  }
}

TEST_CASE("hot reload under stress: deleted, empty, half-written, renamed over, self-including, touched") {
  REQUIRE(context().w != nullptr);
  const fs::path root = fs::temp_directory_path() / "vislab_test_stress";
  fs::remove_all(root);
  writeFile(root / "shaders/t.vert", kVert);
  const fs::path frag = root / "shaders/t.frag";
  writeFile(frag, ::frag("1.0, 0.0, 0.0, 1.0"));
  Program p("stress", root.string(), {{GL_VERTEX_SHADER, "shaders/t.vert"}, {GL_FRAGMENT_SHADER, "shaders/t.frag"}});
  ShaderWatcher watcher(0.0);
  watcher.watch(&p, 0.0);
  REQUIRE(p.valid());
  double now = 1.0;
  auto pollNext = [&] { return watcher.poll(now += 1.0); };
  // Deleted: the error says so, the old program keeps drawing red.
  fs::remove(frag);
  CHECK(pollNext() == 1);
  CHECK(watcher.log().back().message.find("cannot read") != std::string::npos);
  CHECK(renderCentre(p)[0] == 255);
  // Replaced by an empty file, then half-written.
  writeFile(frag, "");
  CHECK(pollNext() == 1);
  CHECK(watcher.log().back().message.find("empty") != std::string::npos);
  writeFile(frag, "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(0.0, 0.0");
  CHECK(pollNext() == 1);
  CHECK_FALSE(watcher.log().back().ok);
  CHECK(renderCentre(p)[0] == 255);
  // An editor's save: write a temporary file, rename it over the original (with a self-include).
  writeFile(root / "shaders/t.frag.tmp",
            "#version 330 core\n#include \"t.frag\"\nout vec4 c;\nvoid main() {\n  c = vec4(0.0, 0.0, 1.0, 1.0);\n}\n");
  fs::rename(root / "shaders/t.frag.tmp", frag);
  CHECK(pollNext() == 1);
  CHECK(watcher.log().back().ok);
  CHECK(renderCentre(p)[2] == 255);
  // Saved again with the same content (a touch): no rebuild.
  const std::string same =
      "#version 330 core\n#include \"t.frag\"\nout vec4 c;\nvoid main() {\n  c = vec4(0.0, 0.0, 1.0, 1.0);\n}\n";
  writeFile(frag, same);
  CHECK(pollNext() == 0);
  fs::remove_all(root);
}

#include "views/volume_view.h"

TEST_CASE("volume view: the pipeline's CPU image becomes the texture, a gradient set the histograms' textures") {
  REQUIRE(context().w != nullptr);
  vislab::app::VolumeView view(VISLAB_SOURCE_DIR, nullptr);
  view.pipeline().setBlocking(true);
  view.pipeline().requestLoad("builtin:ct-phantom:64");
  view.poll();
  REQUIRE(view.pipeline().scene() != nullptr);
  CHECK(view.histogram2dTexture() == 0);  // no gradients yet
  vislab::app::RaycasterSettings rs;
  rs.render.mode = vislab::render::Mode::Tf2d;  // asks for gradients and the second derivative
  view.update(rs, vislab::app::ViewInput{}, 48, 40);
  REQUIRE(view.texture() != 0);
  CHECK(!view.textureFlipped());
  glBindTexture(GL_TEXTURE_2D, view.texture());
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  CHECK(w == 48);
  CHECK(h == 40);
  CHECK(view.histogram2dTexture() != 0);
  CHECK(view.histogramSecondTexture() != 0);
  // A new volume: its histograms are not there until its gradients are.
  rs.render.mode = vislab::render::Mode::Mip;
  view.pipeline().requestLoad("builtin:ct-phantom:32");
  view.poll();
  CHECK(view.histogram2dTexture() == 0);
  CHECK(view.histogramSecondTexture() == 0);
}

TEST_CASE("every GPU row of the render table is a uniform of the ray caster's shaders, by its name") {
  namespace fs = std::filesystem;
  std::string text;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(VISLAB_SOURCE_DIR) / "shaders")) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path());
    text += std::string(std::istreambuf_iterator<char>(in), {});
  }
  // Read through defines (enums, skipping) or packed into a vector uniform (gpu_raycaster.cpp sets those).
  const std::set<std::string> packed = {
      "mode",       "interpolation", "shading",  "gradientScheme", "emptySpaceSkipping", "step",
      "ambient",    "diffuse",       "specular", "specularPower",  "goochBlue",          "goochYellow",
      "goochAlpha", "goochBeta",     "aoRadius", "aoSamples",      "opacityCorrection"};
  for (const auto& f : vislab::render::renderFields()) {
    if (!f.has(vislab::fields::kGpu) || packed.count(f.name)) continue;
    CAPTURE(std::string(f.name));
    const char* type = f.kind == vislab::fields::Kind::Float  ? "float"
                       : f.kind == vislab::fields::Kind::Vec3 ? "vec3"
                       : f.kind == vislab::fields::Kind::Vec4 ? "vec4"
                                                              : "int";
    CHECK(text.find(std::string("uniform ") + type + " " + f.name + ";") != std::string::npos);
  }
}

TEST_CASE("ray inspector: the GPU's TRACE variant records the same samples as the CPU's traceRay") {
  REQUIRE(context().w != nullptr);
  namespace r = vislab::render;
  const auto v = vislab::volume::makeBuiltin("ct-phantom", 48);
  const auto g = vislab::volume::computeGradients(v);
  vislab::app::GpuRaycaster gpu(VISLAB_SOURCE_DIR);
  gpu.setVolume(v, g);
  r::Scene sc;
  sc.volume = &v;
  sc.gradients = &g;
  sc.tf = vislab::tf::makeTable(
      vislab::tf::TransferFunction1D({{0, {0, 0, 0, 0}}, {800, {0.9f, 0.5f, 0.3f, 0.02f}}, {3000, {1, 1, 1, 0.3f}}}),
      v.minValue, v.maxValue);
  sc.tf2d.widgets = {vislab::tf::Widget2D{1800, 900, {1, 0.9f, 0.8f, 0.7f}}};
  const int w = 64, h = 64;
  const auto cam = r::cameraFromAngles(v.dims, 30.0f, 20.0f, 1.0f, false, w, h);
  for (const r::ModeRow& row : r::modeTable()) {
    const r::Mode mode = row.mode;
    for (r::Shading shading : {r::Shading::None, r::Shading::Phong}) {
      r::RenderSettings s;
      s.mode = mode;
      s.shading = shading;
      s.emptySpaceSkipping = false;  // both record every sample
      s.isoValue = 1200.0f;
      CAPTURE(static_cast<int>(mode));
      CAPTURE(static_cast<int>(shading));
      const glm::ivec2 px(33, 30);
      const r::RayTrace cpu = r::traceRay(sc, s, cam.ray(33.0f, 30.0f, w, h), 0.0f);
      REQUIRE(cpu.samples.size() > (mode == r::Mode::Slicer ? 0u : 10u));
      r::RayTrace gpuTrace;
      REQUIRE_MESSAGE(gpu.trace(s, cam, sc.tf, sc.tf2d, w, h, px, gpuTrace), gpu.traceProgram().error());
      REQUIRE(gpuTrace.samples.size() == cpu.samples.size());
      CHECK(gpuTrace.stop == cpu.stop);
      CHECK(gpuTrace.stopT == doctest::Approx(cpu.stopT).epsilon(1e-3));
      float worstValue = 0.0f, worstAcc = 0.0f, worstGradient = 0.0f;
      for (size_t k = 0; k < cpu.samples.size(); ++k) {
        CHECK(gpuTrace.samples[k].t == doctest::Approx(cpu.samples[k].t).epsilon(1e-4));
        worstValue = std::max(worstValue, std::abs(gpuTrace.samples[k].value - cpu.samples[k].value));
        worstAcc = std::max(worstAcc, std::abs(gpuTrace.samples[k].acc.w - cpu.samples[k].acc.w));
        worstGradient = std::max(worstGradient, std::abs(gpuTrace.samples[k].gradient - cpu.samples[k].gradient));
      }
      CHECK(worstValue <= 0.01f * (v.maxValue - v.minValue));  // texture filtering's 8-bit weights
      CHECK(worstAcc <= 2.0f / 255.0f);
      // The gradient magnitude in every mode, shaded or not, on both (the same 8-bit filtering weights).
      CHECK(worstGradient <= 0.01f * g.maxMagnitude);
      if (mode != r::Mode::Slicer)  // the slicer's one sample may lie in a uniform region
        CHECK(
            std::any_of(cpu.samples.begin(), cpu.samples.end(), [](const r::RaySample& x) { return x.gradient > 0; }));
    }
  }
}

#include "views/field2d_view.h"

namespace {
// The 2D view's scene for the tests below: a 4 x 4 field of 0.5 through a grey map, shaded by a LIC of 1.0
// (strength 1, mean 0.5, scale 0.5: l = 0.75, the colour times 2 l = 1.5), one white line (alpha 0.8) along cell
// row 0 from cell 0 to cell 3, drawn at 16 x 16 (4 pixels a cell).
struct Field2DScene {
  vislab::field::ScalarGrid field{4, 4}, lic{4, 4};
  vislab::app::ColormapSettings cm;
  std::vector<vislab::color::Rgb> table{{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}};
  vislab::app::LicShading shading;
  Field2DScene() {
    std::fill(field.data.begin(), field.data.end(), 0.5f);
    std::fill(lic.data.begin(), lic.data.end(), 1.0f);
    cm.mapping.clampMin = 0.0f;
    cm.mapping.clampMax = 1.0f;
    shading = {&lic, 1.0f, 0.5f, 0.5f};
  }
  void render(vislab::app::Field2DView& view) {
    view.lines().segments = {{0.0f, 0.0f}, {3.0f, 0.0f}};
    view.render(field, cm, table, 16, 16, shading);
  }
};
// Red of pixel (x, y) (y from the bottom) of a picture read top row first.
int redAt(const std::vector<unsigned char>& px, int w, int h, int x, int y) {
  return px[(static_cast<size_t>(h - 1 - y) * w + x) * 4];
}
}  // namespace

TEST_CASE("2D view: LIC and lines together each read their own texture (0.5 x 1.5 = 191; on the line 242)") {
  REQUIRE(context().w != nullptr);
  vislab::app::Field2DView view(VISLAB_SOURCE_DIR);
  Field2DScene scene;
  scene.render(view);
  REQUIRE(view.program().valid());
  const auto px = view.target().readRgba();
  // Off the line: 0.5 x 1.5 = 0.75 (191). The LIC read from the lines' texture instead (0 there) gave
  // l = 0.25, 0.5 x 0.5 (64).
  CHECK(std::abs(redAt(px, 16, 16, 8, 8) - 191) <= 1);
  // On it (row 2 from the bottom, cell row 0's centre): 0.8 white over 0.75, 0.8 + 0.2 x 0.75 = 0.95 (242).
  CHECK(std::abs(redAt(px, 16, 16, 8, 2) - 242) <= 1);
  CHECK(std::abs(redAt(px, 16, 16, 8, 3) - 191) <= 1);
}

TEST_CASE("2D view: the picture drawn straight into the window is the framebuffer's, inside the clip only") {
  REQUIRE(context().w != nullptr);
  vislab::app::Field2DView view(VISLAB_SOURCE_DIR);
  Field2DScene scene;
  scene.render(view);
  REQUIRE(view.program().valid());
  const auto copied = view.target().readRgba();
  // Into a 24 x 24 "window" at (4, 4): the framebuffer is not drawn; picture() draws it when asked.
  view.drawIntoWindowAt(glm::ivec4(4, 4, 16, 16));
  scene.render(view);
  Framebuffer window;
  window.resize(24, 24);
  window.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  view.drawIntoWindow(glm::ivec4(0, 0, 24, 24));
  const auto direct = window.readRgba();
  int differ = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) differ += redAt(direct, 24, 24, x + 4, y + 4) != redAt(copied, 16, 16, x, y);
  CHECK(differ == 0);
  CHECK(redAt(direct, 24, 24, 2, 2) == 0);  // outside the rect: the window's own
  // A clip that ends at x = 10 leaves the rest of the rect as it was.
  window.bind();  // readRgba unbinds
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  view.drawIntoWindow(glm::ivec4(0, 0, 10, 24));
  const auto clipped = window.readRgba();
  Framebuffer::unbind();
  CHECK(std::abs(redAt(clipped, 24, 24, 9, 12) - 191) <= 1);
  CHECK(redAt(clipped, 24, 24, 10, 12) == 0);
  const auto picture = view.picture();  // drawn now, as the last render asked
  REQUIRE(picture.texture == view.target().colorTexture());
  CHECK(view.target().readRgba() == copied);
}
