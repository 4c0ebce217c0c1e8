// The memory estimate against what the helpers really allocate, byte sizes as text, and the limit's parsing.
#include <doctest/doctest.h>

#include <malloc.h>
#include <algorithm>

#include <cstdlib>
#include <initializer_list>

#include "vislab/render/raycaster.h"
#include "vislab/render/scene_memory.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/compact_volume.h"
#include "vislab/volume/histogram.h"
#include "vislab/volume/second_derivative.h"

namespace {
// Bytes the process's heap holds now (glibc: the arenas' used blocks plus the mmapped large blocks).
size_t heapInUse() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
}  // namespace

TEST_CASE("memory: byte sizes are parsed and printed as people write them") {
  using vislab::util::parseByteSize;
  CHECK(parseByteSize("2G") == 2ull << 30);
  CHECK(parseByteSize("512M") == 512ull << 20);
  CHECK(parseByteSize("64k") == 64ull << 10);
  CHECK(parseByteSize("1.5GiB") == 3ull << 29);
  CHECK(parseByteSize("12345") == 12345u);
  CHECK(parseByteSize(" 3 GB ") == 3ull << 30);
  CHECK_FALSE(parseByteSize("2x"));
  CHECK_FALSE(parseByteSize("-1G"));
  CHECK_FALSE(parseByteSize(""));
  CHECK_FALSE(parseByteSize("G"));
  CHECK(vislab::util::formatBytes(512) == "512 B");
  CHECK(vislab::util::formatBytes(3ull << 29) == "1.5 GiB");
  CHECK(vislab::util::formatBytes(31ull * (1ull << 30) + (1ull << 30) / 5) == "31.2 GiB");
  CHECK(vislab::util::formatBytes(640ull << 20) == "640.0 MiB");
}

TEST_CASE("memory: VISLAB_MEMORY_LIMIT stands for the memory available; a refusal names both sizes") {
  ::setenv("VISLAB_MEMORY_LIMIT", "2G", 1);
  CHECK(vislab::util::availableMemory() == 2ull << 30);
  ::setenv("VISLAB_MEMORY_LIMIT", "lots", 1);
  CHECK_THROWS_WITH_AS(vislab::util::availableMemory(), doctest::Contains("VISLAB_MEMORY_LIMIT=lots: expected a size"),
                       vislab::Error);
  ::unsetenv("VISLAB_MEMORY_LIMIT");
  CHECK(vislab::util::availableMemory() > 0);
  // 31.2 GiB against 22.1 GiB, the sizes of the message written out by hand.
  const uint64_t gib = 1ull << 30;
  CHECK_THROWS_WITH_AS(vislab::util::requireMemory("ct.nrrd", 31 * gib + gib / 5, 22 * gib + gib / 10),
                       doctest::Contains("ct.nrrd: needs 31.2 GiB, 22.1 GiB available"), vislab::Error);
  CHECK_NOTHROW(vislab::util::requireMemory("ct.nrrd", gib, gib));
}

TEST_CASE("memory: what a render builds, by its settings") {
  using namespace vislab::render;
  RenderSettings s;
  s.mode = Mode::Mip;
  s.shading = Shading::None;
  auto n = sceneNeeds(s, false, false);
  CHECK(n.skipBound);
  CHECK(n.compact);
  CHECK_FALSE(n.gradients);
  s.mode = Mode::Composite;
  s.shading = Shading::Phong;
  n = sceneNeeds(s, false, false);
  CHECK(n.gradients);
  CHECK(n.compactGradients);
  CHECK_FALSE(n.secondDerivative);
  CHECK(n.gradientsFromVoxels);  // the CPU Phong packets can differentiate the voxels instead
  const auto lean = withoutStoredGradients(n);
  CHECK_FALSE(lean.gradients);
  CHECK_FALSE(lean.gradientsSampled);
  CHECK_FALSE(lean.compactGradients);
  CHECK(lean.compact);
  n = sceneNeeds(s, true, false);  // the GPU: gradients as a texture, no 16-bit copies
  CHECK(n.gradients);
  CHECK_FALSE(n.compact);
  CHECK_FALSE(n.gradientsFromVoxels);
  CHECK(withoutStoredGradients(n).gradients);
  // What else reads gradients keeps them: the 2D TF, Gooch, intermediate differences (the packets differentiate
  // centrally), ambient occlusion.
  for (auto change : std::initializer_list<void (*)(RenderSettings&)>{
           [](RenderSettings& t) { t.mode = Mode::Tf2d; }, [](RenderSettings& t) { t.shading = Shading::Gooch; },
           [](RenderSettings& t) { t.gradientScheme = vislab::volume::GradientScheme::Intermediate; },
           [](RenderSettings& t) { t.aoStrength = 0.5f; }}) {
    RenderSettings t = s;
    change(t);
    CHECK_FALSE(sceneNeeds(t, false, false).gradientsFromVoxels);
  }
  // A 1024^3 volume shaded on the CPU without its copies: voxels 4 GiB, gradients 12 GiB, the skip bound's 256^3
  // cells of 4 bytes (64 MiB), and 128^3 bricks of 9 bytes.
  const uint64_t expect = (16ull << 30) + (64ull << 20) + 128ull * 128 * 128 * 9;
  CHECK(totalBytes(memoryEstimate({1024, 1024, 1024}, withoutCompactCopies(sceneNeeds(s, false, false)))) == expect);
  CHECK(helperBytes({1024, 1024, 1024}, withoutCompactCopies(sceneNeeds(s, false, false))) == expect - (4ull << 30));
  // Stored gradients pay below 2^24 voxels; from there Phong differentiates the voxels even where they would fit.
  CHECK(storedGradientsPay({256, 256, 255}));
  CHECK_FALSE(storedGradientsPay({256, 256, 256}));
  CHECK_FALSE(storedGradientsPay({512, 512, 512}));
}

TEST_CASE("memory: native voxels take their type's bytes, as the estimate counts them, and need no 16-bit copy") {
  namespace vol = vislab::volume;
  namespace render = vislab::render;
  vol::Volume v;
  v.dims = {256, 256, 256};  // above volume::kFloatBelowVoxels: kept native
  v.native.emplace<vol::VoxelVector<int16_t>>(v.voxelCount() + vol::kNativePadding, int16_t{-5});
  vol::updateRange(v);
  CHECK(v.minValue == -5.0f);
  CHECK(v.voxelBytes() == (256u * 256 * 256 + 4) * 2);
  render::SceneNeeds n;
  n.compact = n.skipBound = true;
  const auto items = render::memoryEstimate(v.dims, n, v.bytesPerVoxel());
  CHECK(items.front().bytes == v.voxelBytes());
  CHECK(vol::compactVolume(v).empty());
  for (const auto& m : items) CHECK(m.name != std::string("compact voxels"));
  // The bound's 64^3 cells of 4 bytes.
  const auto bound = std::find_if(items.begin(), items.end(), [](const auto& m) { return m.name == "skip bound"; });
  REQUIRE(bound != items.end());
  CHECK(bound->bytes == 64u * 64 * 64 * 4);
  CHECK(vol::boundGrid(v).max.size() * sizeof(float) == bound->bytes);
  // Below 2^24 voxels a render holds them as float32 (the scalar modes read floats faster), and counts them so.
  vol::floatWhereSmall(v);
  CHECK(v.isNative());
  vol::Volume small;
  small.dims = {8, 8, 8};
  small.native.emplace<vol::VoxelVector<int16_t>>(512 + vol::kNativePadding, int16_t{7});
  vol::floatWhereSmall(small);
  CHECK_FALSE(small.isNative());
  CHECK(small.data.size() == 512);
  CHECK(small.at(3, 4, 5) == 7.0f);
  CHECK(render::memoryEstimate(small.dims, {}, 2).front().bytes == 512 * 4);
}

TEST_CASE("memory: the estimate matches the heap the lab's helpers really take, within 10%") {
#if defined(__SANITIZE_ADDRESS__)
  MESSAGE("skipped under AddressSanitizer: its allocator does not report to mallinfo2");
#else
  namespace vol = vislab::volume;
  namespace render = vislab::render;
  const glm::ivec3 dims{96, 80, 64};  // integer voxels in [0, 400], unit spacing: every 16-bit copy is exact
  const size_t before = heapInUse();
  {
    const vol::Volume v =
        vol::makeVolume(dims, [](int x, int y, int z) { return static_cast<float>((x * y + z) % 401); });
    const vol::GradientVolume g = vol::computeGradients(v);
    const render::BrickGrid bricks = render::buildBricks(v);
    const auto h1 = vol::histogram1D(v, 256);
    const auto h2 = vol::histogram2D(v, g, 256, 128);
    const auto second = vol::computeSecondDerivative(g, v.geometry);
    const auto hs = vol::histogramValueSecond(v, second, 256, 128);
    const vol::BoundGrid bound = vol::boundGrid(v);
    const auto compact = vol::compactVolume(v);
    const vol::Volume voxelBound = vol::voxelSkipBound(v);  // the GPU's, and its packing with the voxels
    const std::vector<glm::vec2> packed(v.voxelCount());
    const auto compactGradients = vol::compactGradients(g, v.geometry);
    REQUIRE_FALSE(compact.empty());
    REQUIRE_FALSE(compactGradients.empty());
    const double real = static_cast<double>(heapInUse() - before);
    const double estimate =
        static_cast<double>(render::totalBytes(render::memoryEstimate(dims, render::allSceneNeeds())));
    INFO("heap " << real << " bytes, estimate " << estimate);
    CHECK(estimate == doctest::Approx(real).epsilon(0.10));
  }
#endif
}
