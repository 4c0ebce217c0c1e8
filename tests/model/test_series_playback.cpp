// A series in the lab without a window: the playhead's steps worked out by hand (model/playhead.h), and the volume
// pipeline showing the frame the settings ask for, from the cache where it was read, with a frame of another shape
// refused and the last good frame kept (model/volume_pipeline.h).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "model/playhead.h"
#include "model/volume_pipeline.h"
#include "vislab/io/volume_io.h"
#include "vislab/volume/volume.h"

namespace app = vislab::app;
namespace fs = std::filesystem;

TEST_CASE("playhead: one step per 1 / fps seconds once the frame is shown; once, loop and bounce at the ends") {
  app::TimelineSettings t;
  t.playing = true;
  t.framesPerSecond = 10.0f;  // a step every 0.1 s
  app::Playhead p;
  // 0.06 s: not yet; 0.06 more: 0.12 owed, one step, 0.02 left; a frame not shown yet waits (the owed time capped at
  // one step), then steps once it is.
  CHECK(app::advancePlayhead(t, p, 0, 4, 0.06, true) == 0);
  CHECK(app::advancePlayhead(t, p, 0, 4, 0.06, true) == 1);
  CHECK(p.owed == doctest::Approx(0.02));
  CHECK(app::advancePlayhead(t, p, 1, 4, 5.0, false) == 1);  // a slow read: no backlog of steps
  CHECK(p.owed == doctest::Approx(0.1));
  CHECK(app::advancePlayhead(t, p, 1, 4, 0.0, true) == 2);
  // Loop: after the last frame, the first.
  p = {};
  CHECK(app::advancePlayhead(t, p, 3, 4, 0.1, true) == 0);
  // Bounce: 2 -> 3, then back 3 -> 2 -> 1 -> 0, then forward again.
  t.mode = app::PlayMode::Bounce;
  p = {};
  int f = 2;
  std::vector<int> seen;
  for (int i = 0; i < 6; ++i) seen.push_back(f = app::advancePlayhead(t, p, f, 4, 0.1, true));
  CHECK(seen == std::vector<int>{3, 2, 1, 0, 1, 2});
  // Once: stops at the last frame (the timeline no longer plays).
  t.mode = app::PlayMode::Once;
  p = {};
  CHECK(app::advancePlayhead(t, p, 2, 4, 0.1, true) == 3);
  CHECK(app::advancePlayhead(t, p, 3, 4, 0.1, true) == 3);
  CHECK_FALSE(t.playing);
  // Not playing, or a single frame: the frame stays.
  CHECK(app::advancePlayhead(t, p, 1, 4, 1.0, true) == 1);
  t.playing = true;
  CHECK(app::advancePlayhead(t, p, 0, 1, 1.0, true) == 0);
}

TEST_CASE("volume pipeline: a series shows the frame asked for, held frames at once, a bad frame refused") {
  const fs::path d = fs::temp_directory_path() / "vislab_series_pipeline";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < 4; ++k) {  // frame k is the constant 10 (k + 1); frame 3 has another shape
    const glm::ivec3 dims = k == 3 ? glm::ivec3(6, 5, 5) : glm::ivec3(6, 5, 4);
    vislab::io::writeVolume((d / ("v_" + std::to_string(k) + ".vti")).string(),
                            vislab::volume::makeVolume(dims, [k](int, int, int) { return 10.0f * (k + 1); }));
  }
  app::VolumePipeline p;
  p.setBlocking(true);
  p.requestLoad((d / "v_%d.vti").string());
  REQUIRE(p.seriesStatus().series != nullptr);
  CHECK(p.seriesStatus().series->size() == 4);
  app::RaycasterSettings rs;
  rs.volume = (d / "v_%d.vti").string();
  auto showFrame = [&](int k) {
    rs.frame = k;
    p.update(rs, {}, 32, 24);
    REQUIRE(p.scene() != nullptr);
    return p.scene()->volume.maxValue;
  };
  CHECK(showFrame(0) == 10.0f);
  CHECK(showFrame(2) == 30.0f);
  CHECK(p.seriesStatus().shown == 2);
  CHECK(p.seriesStatus().cached == std::vector<int>{0, 2});
  const auto* heldFrame = p.scene();
  CHECK(showFrame(0) == 10.0f);  // from the cache: no read
  CHECK(p.loadStatus().error.empty());
  CHECK(showFrame(2) == 30.0f);
  CHECK(p.scene() == heldFrame);  // the same scene, not read again
  // Frame 3 has another shape: refused with its file named, frame 2 stays on screen.
  CHECK(showFrame(3) == 30.0f);
  CHECK(p.loadStatus().error.find("v_3.vti: frame 3 is 6 x 5 x 5") != std::string::npos);
  CHECK(p.seriesStatus().shown == 2);
  // Past the end: the last frame (the setting clamped).
  rs.frame = 9;
  p.update(rs, {}, 32, 24);
  CHECK(rs.frame == 3);
  // A single volume is no series.
  p.requestLoad("builtin:ct-phantom:16");
  p.poll();
  CHECK(p.seriesStatus().series == nullptr);
}

TEST_CASE("volume pipeline: the range over the series replaces each frame's own, and goes back") {
  const fs::path d = fs::temp_directory_path() / "vislab_series_range";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < 3; ++k)  // frame k: 10 (k + 1) + x, x = 0..5
    vislab::io::writeVolume(
        (d / ("v_" + std::to_string(k) + ".vti")).string(),
        vislab::volume::makeVolume({6, 5, 4}, [k](int x, int, int) { return 10.0f * (k + 1) + x; }));
  app::VolumePipeline p;
  p.setBlocking(true);  // the scan is waited for as the frames are
  p.requestLoad((d / "v_%d.vti").string());
  app::RaycasterSettings rs;
  rs.volume = (d / "v_%d.vti").string();
  rs.frame = 1;
  p.update(rs, {}, 32, 24);
  REQUIRE(p.scene() != nullptr);
  CHECK(p.scene()->volume.minValue == 20.0f);  // frame 1's own: 20 .. 25
  CHECK(p.scene()->volume.maxValue == 25.0f);
  const unsigned revision = p.gradientRevision();
  rs.seriesRange = true;
  p.update(rs, {}, 32, 24);                    // starts the scan, waits for it, applies it
  CHECK(p.scene()->volume.minValue == 10.0f);  // every frame: 10 .. 35
  CHECK(p.scene()->volume.maxValue == 35.0f);
  CHECK(p.gradientRevision() != revision);  // the views take the range
  // The histogram shown is the series': 256 bins over 10 .. 35, each of the 18 values 20 times (6 x 5 x 4 voxels a
  // frame, one value a column), in bin floor((v - 10) / 25 x 256).
  const auto* h = p.valueHistogram();
  REQUIRE(h != nullptr);
  CHECK(h->lo == 10.0f);
  CHECK(h->hi == 35.0f);
  REQUIRE(h->counts.size() == 256);
  std::vector<double> want(256, 0.0);
  for (int k = 0; k < 3; ++k)
    for (int x = 0; x < 6; ++x) want[size_t(std::min(255, int((10.0 * k + x) / 25.0 * 256.0)))] += 20.0;
  CHECK(h->counts == want);
  rs.frame = 0;
  p.update(rs, {}, 32, 24);
  CHECK(p.scene()->volume.maxValue == 35.0f);  // another frame, the same range
  rs.seriesRange = false;
  p.update(rs, {}, 32, 24);
  CHECK(p.scene()->volume.minValue == 10.0f);  // frame 0's own: 10 .. 15
  CHECK(p.scene()->volume.maxValue == 15.0f);
  CHECK(p.valueHistogram()->hi == 15.0f);  // and its own histogram
}

TEST_CASE("volume pipeline: a frame is on screen once its picture is; playing renders at the drag's scale, live only") {
  const fs::path d = fs::temp_directory_path() / "vislab_series_onscreen";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < 3; ++k)
    vislab::io::writeVolume((d / ("v_" + std::to_string(k) + ".vti")).string(),
                            vislab::volume::makeVolume({12, 10, 8}, [k](int x, int, int) { return 10.0f * k + x; }));
  app::VolumePipeline p;  // live: loads and renders run in the background
  p.requestLoad((d / "v_%d.vti").string());
  app::RaycasterSettings rs;
  rs.volume = (d / "v_%d.vti").string();
  rs.render.mode = vislab::render::Mode::Mip;
  // Updates until a picture of the frame asked for comes (the jobs finish on their threads, and pictures of the
  // frame before may come first; a generous bound, not a timing).
  auto picture = [&](const app::ViewInput& in) -> std::shared_ptr<const vislab::render::Image> {
    for (int i = 0; i < 20000; ++i) {
      p.update(rs, in, 64, 48);
      if (auto img = p.takeImage(); img && p.seriesStatus().imaged == rs.frame) return img;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return nullptr;
  };
  auto img = picture({});
  REQUIRE(img != nullptr);
  CHECK(img->width == 64);  // still: the whole view
  CHECK(p.seriesStatus().onScreen(0));
  // Frame 1 asked for: read, shown, but not on screen until its picture is (a render is started and collected by a
  // later update), so the playhead waits for it.
  app::ViewInput playing;
  playing.playing = true;
  rs.frame = 1;
  p.update(rs, playing, 64, 48);
  CHECK_FALSE(p.seriesStatus().onScreen(1));
  img = picture(playing);
  REQUIRE(img != nullptr);
  CHECK(p.seriesStatus().onScreen(1));
  CHECK(img->width <= static_cast<int>(64 * rs.interactiveScale));  // the drag's scale while the series plays
  CHECK(p.frameImages().size() >= 2);
  CHECK(p.frameImages().back().frame == 1);
  // Offline (--frames, a movie, a screenshot) every frame renders whole, playing or not.
  p.setBlocking(true);
  rs.frame = 2;
  p.update(rs, playing, 64, 48);
  img = p.takeImage();
  REQUIRE(img != nullptr);
  CHECK(img->width == 64);
  CHECK(p.seriesStatus().onScreen(2));
}

TEST_CASE("volume pipeline: playing, the two frames after the shown one are read ahead; still, only the next") {
  const fs::path d = fs::temp_directory_path() / "vislab_series_ahead";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < 6; ++k)  // frame k is the constant k + 1, so a frame's range names it
    vislab::io::writeVolume((d / ("v_" + std::to_string(k) + ".vti")).string(),
                            vislab::volume::makeVolume({8, 6, 5}, [k](int, int, int) { return k + 1.0f; }));
  app::VolumePipeline p;  // live: the reads run in the background
  p.requestLoad((d / "v_%d.vti").string());
  app::RaycasterSettings rs;
  rs.volume = (d / "v_%d.vti").string();
  rs.render.mode = vislab::render::Mode::Mip;
  // Updates until the cache holds `want` (the reads finish on their threads: a generous bound, not a timing).
  auto cacheHolds = [&](const app::ViewInput& in, const std::vector<int>& want) {
    for (int i = 0; i < 20000; ++i) {
      p.update(rs, in, 16, 12);
      const auto c = p.seriesStatus().cached;
      if (std::all_of(want.begin(), want.end(), [&](int f) { return std::count(c.begin(), c.end(), f) > 0; }))
        return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  };
  // Still at frame 0: frame 1 is read ahead, and nothing beyond it (a still view does not read the series away).
  REQUIRE(cacheHolds({}, {0, 1}));
  for (int i = 0; i < 50; ++i) p.update(rs, {}, 16, 12), std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(p.seriesStatus().cached == std::vector<int>{0, 1});
  // Playing at frame 3 (asked for, read, shown): frames 4 and 5 both come, on the two reads.
  app::ViewInput playing;
  playing.playing = true;
  rs.frame = 3;
  REQUIRE(cacheHolds(playing, {3, 4, 5}));
  CHECK(p.seriesStatus().shown == 3);
  CHECK(p.scene()->volume.maxValue == 4.0f);
  // The frame read ahead is shown from the cache when the playhead gets there: its own voxels.
  rs.frame = 5;
  p.update(rs, playing, 16, 12);
  CHECK(p.seriesStatus().shown == 5);
  CHECK(p.scene()->volume.maxValue == 6.0f);
}

TEST_CASE("volume pipeline: the second frame ahead waits where two reads would not fit in the memory limit") {
  const fs::path d = fs::temp_directory_path() / "vislab_series_ahead_limit";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 0; k < 6; ++k)
    vislab::io::writeVolume((d / ("v_" + std::to_string(k) + ".vti")).string(),
                            vislab::volume::makeVolume({8, 6, 5}, [k](int, int, int) { return k + 1.0f; }));
  // A frame's load reckons about 0.5 MiB (its histograms' estimate dominates): 1 MiB lets one read at a time in,
  // not two beside the frames held.
  ::setenv("VISLAB_MEMORY_LIMIT", "1M", 1);
  {
    app::VolumePipeline p;
    p.requestLoad((d / "v_%d.vti").string());
    app::RaycasterSettings rs;
    rs.volume = (d / "v_%d.vti").string();
    rs.render.mode = vislab::render::Mode::Mip;
    app::ViewInput playing;
    playing.playing = true;
    rs.frame = 2;
    bool next = false;
    for (int i = 0; i < 20000 && !next; ++i) {  // until frame 3 is read ahead (a generous bound, not a timing)
      p.update(rs, playing, 16, 12);
      const auto c = p.seriesStatus().cached;
      next = p.seriesStatus().shown == 2 && std::count(c.begin(), c.end(), 3) > 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    REQUIRE(next);
    CHECK(p.loadStatus().error.empty());
    // Frame 4 comes only on the one read, after 3: it is not being read beside 3, and any read of it started after.
    const auto c = p.seriesStatus().cached;
    CHECK(std::count(c.begin(), c.end(), 4) == 0);
  }
  ::unsetenv("VISLAB_MEMORY_LIMIT");
}
