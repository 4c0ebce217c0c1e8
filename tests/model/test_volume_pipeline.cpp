// The volume view's pipeline without a window (model/volume_pipeline.h): what is built when, what is refused where
// memory is short, the drag budget on an injected clock, the GPU's frames and cancelling.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>

#include "model/volume_pipeline.h"
#include "vislab/util/memory.h"

namespace {
// Loads `path` and waits for it (and every later job: blocking), as a scripted lab does.
void loadBlocking(vislab::app::VolumePipeline& p, const char* path) {
  p.setBlocking(true);
  p.requestLoad(path);
  p.poll();
  REQUIRE(p.scene() != nullptr);
}
}  // namespace

TEST_CASE("volume pipeline: the drag scale keeps the render within its budget") {
  using vislab::app::VolumePipeline;
  // 1 us per pixel over a 1000 x 500 view: the full view costs 500 ms; a 20 ms budget fits 20000 pixels,
  // scale sqrt(20000 / 500000) = 0.2.
  CHECK(VolumePipeline::dragScale(0.0f, 0.35f, 1e-3f, 1000, 500, 20.0f) == doctest::Approx(0.2f));
  // Cheap renders stay at the interactive scale; no budget or no cost yet: the interactive scale.
  CHECK(VolumePipeline::dragScale(0.0f, 0.35f, 1e-5f, 1000, 500, 20.0f) == 0.35f);
  CHECK(VolumePipeline::dragScale(0.0f, 0.35f, 1e-3f, 1000, 500, 0.0f) == 0.35f);
  CHECK(VolumePipeline::dragScale(0.0f, 0.35f, 0.0f, 1000, 500, 20.0f) == 0.35f);
  // Never below 0.05 (a very slow render: sqrt(20 / 5e6) = 0.002).
  CHECK(VolumePipeline::dragScale(0.0f, 0.35f, 10.0f, 1000, 500, 20.0f) == 0.05f);
  // Hysteresis, with a fit of 0.2: 0.21 (the fit 5% lower) and 0.175 (14% higher) are kept; 0.25 (20% lower)
  // and 0.16 (25% higher) move to 0.2.
  CHECK(VolumePipeline::dragScale(0.21f, 0.35f, 1e-3f, 1000, 500, 20.0f) == 0.21f);
  CHECK(VolumePipeline::dragScale(0.175f, 0.35f, 1e-3f, 1000, 500, 20.0f) == 0.175f);
  CHECK(VolumePipeline::dragScale(0.25f, 0.35f, 1e-3f, 1000, 500, 20.0f) == doctest::Approx(0.2f));
  CHECK(VolumePipeline::dragScale(0.16f, 0.35f, 1e-3f, 1000, 500, 20.0f) == doctest::Approx(0.2f));
  // A scale above a lowered interactive one is not kept.
  CHECK(VolumePipeline::dragScale(0.3f, 0.1f, 1e-5f, 1000, 500, 20.0f) == 0.1f);
}

TEST_CASE("volume pipeline: a volume that would not fit is refused with a message, and the previous one stays") {
  using vislab::app::VolumePipeline;
  ::setenv("VISLAB_MEMORY_LIMIT", "6M", 1);
  {
    VolumePipeline view;
    view.setBlocking(true);
    view.requestLoad("builtin:ct-phantom:64");  // 64 x 64 x 48: voxels, bound grid, 16-bit copy, about 1.6 MiB
    view.poll();
    REQUIRE(view.scene() != nullptr);
    CHECK(view.loadStatus().error.empty());
    // The Raycaster panel's figures: each helper as its arrays hold it (voxels 64 * 64 * 48 * 4 bytes); no
    // gradients until a setting needs them.
    const auto items = view.memoryInUse();
    REQUIRE(!items.empty());
    CHECK(items.front().name == "voxels");
    CHECK(items.front().bytes == 64u * 64 * 48 * 4);
    CHECK(std::none_of(items.begin(), items.end(), [](const auto& m) { return m.name == "gradients"; }));
    // builtin:ct-phantom:128 counts as at most 128^3 voxels: the voxels take 8 MiB and the bound's 32^3 cells 128 KiB;
    // 16^3 bricks of 9 bytes and the histograms' (256 + 2 * 256 * 128) doubles bring it to 9082880 bytes, 8.7 MiB.
    view.requestLoad("builtin:ct-phantom:128");
    view.poll();
    CHECK(view.loadStatus().error ==
          "error: builtin:ct-phantom:128: needs 8.7 MiB, 6.0 MiB available (VISLAB_MEMORY_LIMIT or the system's "
          "free memory)");
    REQUIRE(view.scene() != nullptr);
    CHECK(view.scene()->path == "builtin:ct-phantom:64");
  }
  ::unsetenv("VISLAB_MEMORY_LIMIT");
}

TEST_CASE("volume pipeline: gradients are built when shading first needs them, and refused where they would not fit") {
  using vislab::app::VolumePipeline;
  const vislab::app::ViewInput still;
  // Phong: the gradients alone; the 2D TF under a 3 MiB limit: gradients and second derivative refused, even
  // without the 16-bit copy.
  for (const char* limit : {"", "3M"}) {
    vislab::app::RaycasterSettings rs;
    rs.render.mode = *limit ? vislab::render::Mode::Tf2d : vislab::render::Mode::Composite;
    rs.render.shading = vislab::render::Shading::Phong;
    ::setenv("VISLAB_MEMORY_LIMIT", limit, 1);
    VolumePipeline view;
    loadBlocking(view, "builtin:ct-phantom:64");
    const uint64_t held = vislab::render::totalBytes(view.memoryInUse());
    view.update(rs, still, 32, 32);
    const auto items = view.memoryInUse();
    auto named = [&](const char* n) {
      return std::find_if(items.begin(), items.end(), [&](const auto& m) { return m.name == n; });
    };
    INFO("limit '" << limit << "': " << view.loadStatus().error);
    if (*limit == 0) {
      REQUIRE(view.scene()->gradients != nullptr);
      REQUIRE(named("gradients") != items.end());
      CHECK(named("gradients")->bytes == 64u * 64 * 48 * 12);
      CHECK(named("second derivative") == items.end());  // only the 2D TF mode asks for it
      CHECK(view.loadStatus().error.empty());
    } else {
      // Gradients and second derivative: 196608 voxels x 16 bytes = 3.0 MiB, beside what the scene holds.
      CHECK(named("gradients") == items.end());
      CHECK(view.loadStatus().error == "error: builtin:ct-phantom:64: gradients: needs 3.0 MiB, " +
                                           vislab::util::formatBytes((3ull << 20) - held) +
                                           " available (VISLAB_MEMORY_LIMIT or the system's free memory)");
      CHECK(view.lastRenderMs() > 0.0f);  // the view renders on, unshaded
    }
  }
  ::unsetenv("VISLAB_MEMORY_LIMIT");
}

TEST_CASE("volume pipeline: the 16-bit copy makes room for gradients that would not fit beside it") {
  using vislab::app::VolumePipeline;
  // ct-phantom:64 (196608 voxels) holds voxels 786432 bytes, the bound's 16 x 16 x 12 cells 12288, its 16-bit copy
  // 196609 x 2 = 393218, 384 bricks' minima and maxima 3072 and 256 histogram bins 2048: 1197058 bytes. Phong's
  // gradients take 196608 x 12 = 2359296: under 3.2 MiB (3355443 bytes) they fit only once the copy is gone.
  ::setenv("VISLAB_MEMORY_LIMIT", "3.2M", 1);
  {
    VolumePipeline view;
    loadBlocking(view, "builtin:ct-phantom:64");
    REQUIRE(view.scene()->compact != nullptr);
    CHECK(vislab::render::totalBytes(view.memoryInUse()) == 1197058u);
    // Phong differentiates the voxels where they do not fit: the copy stays, no gradients, a note, a picture.
    vislab::app::RaycasterSettings rs;
    rs.render.mode = vislab::render::Mode::Composite;
    rs.render.shading = vislab::render::Shading::Phong;
    view.update(rs, vislab::app::ViewInput{}, 32, 32);
    INFO(view.loadStatus().error);
    CHECK(view.scene()->compact != nullptr);
    CHECK(view.scene()->gradients == nullptr);
    CHECK(view.loadStatus().error.empty());
    REQUIRE(!view.scene()->volume.warnings.empty());
    CHECK(view.scene()->volume.warnings.back().find("Phong differentiates the voxels") != std::string::npos);
    CHECK(view.lastRenderMs() > 0.0f);
    // Gooch reads stored gradients alone: the copy goes to make room for them.
    rs.render.shading = vislab::render::Shading::Gooch;
    view.update(rs, vislab::app::ViewInput{}, 32, 32);
    CHECK(view.scene()->compact == nullptr);
    REQUIRE(view.scene()->gradients != nullptr);
    CHECK(view.loadStatus().error.empty());
    CHECK(view.scene()->volume.warnings.back().find("made room for the gradients") != std::string::npos);
  }
  ::unsetenv("VISLAB_MEMORY_LIMIT");
}

TEST_CASE("volume pipeline: Phong shades from the voxels until the gradients are built, with the same picture") {
  using vislab::app::VolumePipeline;
  vislab::app::RaycasterSettings rs;
  rs.render.mode = vislab::render::Mode::Composite;
  rs.render.shading = vislab::render::Shading::Phong;
  std::vector<uint8_t> pictures[2];
  for (const char* limit : {"3.2M", ""}) {  // no room for gradients (the voxels differentiated), then room
    ::setenv("VISLAB_MEMORY_LIMIT", limit, 1);
    VolumePipeline view;
    loadBlocking(view, "builtin:ct-phantom:64");
    view.update(rs, vislab::app::ViewInput{}, 48, 40);
    CHECK((view.scene()->gradients != nullptr) == (*limit == 0));
    const auto img = view.takeImage();
    REQUIRE(img != nullptr);
    REQUIRE(img->width * img->height == 48 * 40);
    pictures[*limit == 0] = vislab::render::toRgba8(*img);
    CHECK(view.takeImage() == nullptr);  // taken once
  }
  ::unsetenv("VISLAB_MEMORY_LIMIT");
  REQUIRE(pictures[0].size() == 48u * 40 * 4);
  int lit = 0, differ = 0;
  for (size_t i = 0; i < pictures[0].size(); ++i) {
    lit += i % 4 == 0 && pictures[1][i] > 8;
    differ += std::abs(pictures[0][i] - pictures[1][i]) > 1;
  }
  CHECK(lit > 200);  // the phantom shows
  CHECK(differ == 0);
}

TEST_CASE("volume pipeline: the drag preview's size, by hand") {
  using vislab::app::VolumePipeline;
  CHECK(VolumePipeline::previewDims({256, 256, 192}) == glm::ivec3(128, 128, 96));      // halved once
  CHECK(VolumePipeline::previewDims({512, 512, 512}) == glm::ivec3(256, 256, 256));     // 2^24 voxels: kept
  CHECK(VolumePipeline::previewDims({1024, 1024, 1024}) == glm::ivec3(256, 256, 256));  // 512^3 is halved again
  // 513 x 512 x 500 is 131 million voxels: halved again (rounding up) to 257 x 256 x 250, 16.4 million.
  CHECK(VolumePipeline::previewDims({1025, 1024, 1000}) == glm::ivec3(257, 256, 250));
}

TEST_CASE("volume pipeline: a large volume's half-resolution preview is marched while a drag cannot keep up") {
  using vislab::app::VolumePipeline;
  VolumePipeline view;
  view.setBlocking(true);
  // Every reading of the clock is 100 ms after the last: each render takes at least 100 ms, whatever the machine,
  // so the full resolution cannot keep a 120 fps budget (no real time is measured).
  auto ticks = std::make_shared<std::atomic<int64_t>>(0);
  view.setClock([ticks] { return vislab::app::TimePoint{} + std::chrono::milliseconds(100 * ++*ticks); });
  view.requestLoad("builtin:ct-phantom:256");  // 256 x 256 x 192: above kPreviewVoxels
  view.poll();
  REQUIRE(view.scene() != nullptr);
  REQUIRE(view.scene()->volume.voxelCount() >= vislab::app::kPreviewVoxels);
  vislab::app::RaycasterSettings rs;
  rs.render.mode = vislab::render::Mode::Mip;
  rs.dragFps = 120.0f;  // a budget of under 8 ms: the full resolution's interactive scale cannot keep it
  view.update(rs, vislab::app::ViewInput{}, 1280, 720);  // a full render, and the preview built (blocking)
  REQUIRE(view.scene()->preview != nullptr);
  CHECK(view.scene()->preview->volume.dims == glm::ivec3(128, 128, 96));
  const auto items = view.memoryInUse();
  CHECK(std::any_of(items.begin(), items.end(), [](const auto& m) { return m.name == "drag preview"; }));
  vislab::app::ViewInput drag;
  drag.hovered = drag.leftDown = true;
  drag.mouseDelta = {4.0f, 0.0f};
  for (int i = 0; i < 4; ++i) view.update(rs, drag, 1280, 720);
  const auto& renders = view.dragRenders();
  REQUIRE(!renders.empty());
  CHECK(std::any_of(renders.begin(), renders.end(), [](const auto& r) { return r.preview; }));
  // Released: the full resolution again.
  view.update(rs, vislab::app::ViewInput{}, 1280, 720);
  CHECK(view.lastRenderSize() == glm::ivec2(1280, 720));
  // MIP reads no gradients, so the preview has none (12 + 8 bytes a voxel saved); shading builds them for the
  // volume and then for the preview, in the settings' scheme, and the shaded drags march the preview again.
  CHECK(view.scene()->preview->gradients == nullptr);
  rs.render.mode = vislab::render::Mode::Composite;
  rs.render.shading = vislab::render::Shading::Phong;
  rs.render.gradientScheme = vislab::volume::GradientScheme::Intermediate;
  view.update(rs, vislab::app::ViewInput{}, 1280, 720);
  REQUIRE(view.scene()->gradients != nullptr);
  REQUIRE(view.scene()->preview->gradients != nullptr);
  CHECK(view.scene()->preview->gradients->scheme == vislab::volume::GradientScheme::Intermediate);
  CHECK(view.scene()->preview->gradients->gradients.dims == glm::ivec3(128, 128, 96));
  const size_t before = view.dragRenders().size();
  for (int i = 0; i < 4; ++i) view.update(rs, drag, 1280, 720);
  const auto& shaded = view.dragRenders();
  REQUIRE(shaded.size() > before);
  CHECK(std::any_of(shaded.begin() + static_cast<long>(before), shaded.end(), [](const auto& r) { return r.preview; }));
}

TEST_CASE("volume pipeline: the GPU's frames are planned, not rendered, at the drag's interactive scale") {
  using vislab::app::VolumePipeline;
  VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:64");
  vislab::app::RaycasterSettings rs;
  rs.gpu = true;
  rs.render.mode = vislab::render::Mode::Mip;
  const vislab::app::VolumeFrame still = p.update(rs, vislab::app::ViewInput{}, 400, 300);
  CHECK(still.gpu);
  CHECK(still.w == 400);
  CHECK(still.h == 300);
  CHECK(p.takeImage() == nullptr);  // nothing rendered on the CPU
  // The GPU needs the gradients (its textures carry them): the blocking update built them.
  CHECK(p.scene()->gradients != nullptr);
  // A drag: the interactive scale (0.35 by default), 140 x 105 pixels; the same settings give the same key.
  vislab::app::ViewInput drag;
  drag.hovered = drag.leftDown = true;
  drag.mouseDelta = {10.0f, 0.0f};
  const float azimuth = rs.azimuth;
  const vislab::app::VolumeFrame dragged = p.update(rs, drag, 400, 300);
  CHECK(rs.azimuth == doctest::Approx(azimuth - 4.0f));  // 0.4 degrees a pixel, to the left
  CHECK(dragged.w == 140);
  CHECK(dragged.h == 105);
  CHECK(dragged.key != still.key);
  drag.mouseDelta = {0.0f, 0.0f};
  CHECK(p.update(rs, drag, 400, 300).key == dragged.key);  // held still: the same picture
  p.noteGpuFrame(12.5f, {140, 105});
  CHECK(p.lastRenderMs() == 12.5f);
  CHECK(p.lastRenderSize() == glm::ivec2(140, 105));
}

TEST_CASE("volume pipeline: the occlusion grid is built for ambient occlusion and rebuilt when the TF changes") {
  using vislab::app::VolumePipeline;
  VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:48");
  vislab::app::RaycasterSettings rs;
  rs.render.mode = vislab::render::Mode::Composite;
  p.update(rs, vislab::app::ViewInput{}, 32, 32);
  CHECK(p.occlusion(rs) == nullptr);  // no ambient occlusion: no grid
  CHECK(p.occlusionStatus().dims == glm::ivec3(0));
  rs.render.aoStrength = 0.5f;
  p.update(rs, vislab::app::ViewInput{}, 32, 32);
  REQUIRE(p.occlusion(rs) != nullptr);
  const glm::ivec3 dims = p.occlusionStatus().dims;
  CHECK(dims.x > 0);
  CHECK(!p.occlusionStatus().computing);
  const unsigned revision = p.occlusionRevision();
  p.update(rs, vislab::app::ViewInput{}, 32, 32);  // nothing changed: the same grid
  CHECK(p.occlusionRevision() == revision);
  rs.tfPoints = {{0.0f, {0, 0, 0, 0}}, {3000.0f, {1, 1, 1, 0.8f}}};  // another classification
  p.update(rs, vislab::app::ViewInput{}, 32, 32);
  CHECK(p.occlusionRevision() == revision + 1);
  CHECK(p.occlusion(rs)->dims == dims);
  const auto items = p.memoryInUse();
  CHECK(std::any_of(items.begin(), items.end(), [](const auto& m) { return m.name == "occlusion grid"; }));
}

TEST_CASE("volume pipeline: a cancelled load says so and keeps the volume shown; a newer request wins") {
  using vislab::app::VolumePipeline;
  VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:32");
  p.setBlocking(false);
  // 256 x 256 x 192 voxels take far longer to build than the next line takes to run: the flag is read between steps.
  p.requestLoad("builtin:ct-phantom:256");
  CHECK(p.loadStatus().loading);
  p.cancelLoad();
  p.setBlocking(true);
  p.poll();
  CHECK(p.scene()->path == "builtin:ct-phantom:32");
  CHECK(p.loadStatus().error.find("cancelled") != std::string::npos);
  CHECK(!p.loadStatus().loading);
  // Two requests in a row: the first is cancelled by the second, which is what shows.
  p.setBlocking(false);
  p.requestLoad("builtin:ct-phantom:256");
  p.requestLoad("builtin:ct-phantom:40");
  p.setBlocking(true);
  p.poll();
  CHECK(p.scene()->path == "builtin:ct-phantom:40");
  CHECK(p.loadStatus().error.empty());
  CHECK(p.loadStatus().loaded == "builtin:ct-phantom:40");
}
