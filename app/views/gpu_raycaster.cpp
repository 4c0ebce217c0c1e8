#include "views/gpu_raycaster.h"
#include "views/raycast_uniforms.h"

#include "vislab/render/march_plan.h"
#include "vislab/render/settings_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "vislab/volume/bound_grid.h"

namespace vislab::app {

namespace {
// The 2D TF's widgets (at most 8) as raycast.frag's classify2D reads them.
void setWidgetUniforms(const gl::Program& P, const tf::TransferFunction2D& tf2d) {
  const int n = std::min<int>(8, static_cast<int>(tf2d.widgets.size()));
  P.set("widgetCount", n);
  for (int i = 0; i < n; ++i) {
    const auto& wd = tf2d.widgets[i];
    const std::string k = "[" + std::to_string(i) + "]";
    P.set(("widgetColor" + k).c_str(), wd.color);
    P.set(("widgetShape" + k).c_str(),
          glm::vec4(wd.intensity, wd.radius, wd.shape == tf::WidgetShape::Rectangle ? 1.0f : 0.0f, 0.0f));
    P.set(("widgetBand" + k).c_str(), glm::vec4(wd.gradientLo, wd.gradientHi, wd.secondLo, wd.secondHi));
  }
}
}  // namespace

namespace {
// The texture format that holds native voxels of type T exactly, normalised (the fetch gives stored / scale): the
// unsigned ones and signed ones above their type's minimum, which a signed normalised texel cannot hold. 8-bit
// voxels go into 16-bit texels too: an R8 texture's filtered fetch may keep 8 bits (llvmpipe's is 2 levels off).
struct NativeFormat {
  GLenum internal, type;
  float scale;
};
template <typename T>
std::optional<NativeFormat> nativeFormat(const volume::Volume& v) {
  if constexpr (std::is_same_v<T, uint8_t>) return NativeFormat{GL_R16, GL_UNSIGNED_BYTE, 255.0f};
  if constexpr (std::is_same_v<T, uint16_t>) return NativeFormat{GL_R16, GL_UNSIGNED_SHORT, 65535.0f};
  if constexpr (std::is_same_v<T, int8_t>)
    if (v.minValue > -128.0f) return NativeFormat{GL_R16_SNORM, GL_BYTE, 127.0f};
  if constexpr (std::is_same_v<T, int16_t>)
    if (v.minValue > -32768.0f) return NativeFormat{GL_R16_SNORM, GL_SHORT, 32767.0f};
  return std::nullopt;
}
}  // namespace

// R16 or R16_SNORM for native voxels where exact, else R32F (float voxels, or a float copy of native
// ones while it uploads); returns the factor that turns a fetch into data units.
float GpuRaycaster::uploadVoxels(gl::Texture& tex, const volume::Volume& v) {
  const glm::ivec3 d = v.dims;
  return volume::visitVoxels(v, [&](const auto* voxels) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(voxels)>>;
    if constexpr (!std::is_same_v<T, float>) {
      if (const auto f = nativeFormat<T>(v)) {
        tex.upload(d.x, d.y, d.z, f->internal, GL_RED, f->type, voxels);
        return f->scale;
      }
      tex.upload(d.x, d.y, d.z, GL_R32F, GL_RED, GL_FLOAT, volume::floatVoxels(v).data());
    } else {
      tex.upload(d.x, d.y, d.z, GL_R32F, GL_RED, GL_FLOAT, voxels);
    }
    return 1.0f;
  });
}

GpuRaycaster::GpuRaycaster(const std::string& shaderRoot)
    : program_("raycast", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/raycast.frag"}}),
      traceProgram_("raycast trace", shaderRoot,
                    {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/raycast.frag"}}),
      meshLayers_(shaderRoot) {}

void GpuRaycaster::setVolume(const volume::Volume& v, const volume::GradientVolume& g,
                             const volume::SecondDerivativeVolume* second, unsigned revision, bool boundSkip) {
  boundSkip_ = boundSkip;
  volume_ = &v;
  geometry_ = v.geometry;
  if (&v != uploadedVolume_ || v.dims != dims_) {
    boundUploaded_ = nullptr;
    voxelScale_ = uploadVoxels(volumeTex_, v);
    dims_ = v.dims;
    minV_ = v.minValue;
    maxV_ = v.maxValue;
  } else if (revision == revision_) {
    return;
  }
  uploadedVolume_ = &v;
  revision_ = revision;
  if (g.data.size() != v.voxelCount()) return;
  const bool third = second && second->data.size() == v.voxelCount();
  std::vector<glm::vec4> packed(g.data.size());
  for (size_t i = 0; i < packed.size(); ++i) packed[i] = glm::vec4(g.data[i], third ? second->data[i] : 0.0f);
  gradientTex_.upload(g.dims.x, g.dims.y, g.dims.z, GL_RGBA32F, GL_RGBA, GL_FLOAT, packed.data());
  maxG_ = g.maxMagnitude;
  maxSecond_ = third ? second->maxAbs : 0.0f;
}

void GpuRaycaster::setBricks(const render::BrickGrid* b, unsigned revision) {
  hasBricks_ = b && !b->maxV.empty() && b->empty.size() == b->maxV.size();
  if (!hasBricks_ || revision == brickRevision_) return;
  // r: the brick and its 26 neighbours are transparent, so every point within 8 voxels of any point in it is
  // (compositing jumps 8 voxels on one fetch, see shaders/raycast.frag); g: the brick's maximum (MIP).
  const glm::ivec3 n = b->bricks;
  auto at = [&](int x, int y, int z) { return (static_cast<size_t>(z) * n.y + y) * n.x + x; };
  std::vector<glm::vec2> texels(b->maxV.size());
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        bool clear = true;
        for (int c = std::max(0, z - 1); c <= std::min(n.z - 1, z + 1) && clear; ++c)
          for (int bb = std::max(0, y - 1); bb <= std::min(n.y - 1, y + 1) && clear; ++bb)
            for (int a = std::max(0, x - 1); a <= std::min(n.x - 1, x + 1) && clear; ++a)
              clear = b->empty[at(a, bb, c)] != 0;
        texels[at(x, y, z)] = {clear ? 1.0f : 0.0f, b->maxV[at(x, y, z)]};
      }
  brickTex_.upload(b->bricks.x, b->bricks.y, b->bricks.z, GL_RG32F, GL_RG, GL_FLOAT, texels.data());
  brickTex_.setFilter(GL_NEAREST);
  brickCount_ = b->bricks;
  brickRevision_ = revision;
}

void GpuRaycaster::setOcclusion(const render::OcclusionVolume* o, unsigned revision) {
  hasOcclusion_ = o && !o->empty();
  if (!hasOcclusion_ || revision == occlusionRevision_) return;
  occlusionTex_.upload(o->dims.x, o->dims.y, o->dims.z, GL_R32F, GL_RED, GL_FLOAT, o->data.data());
  occlusionDims_ = o->dims;
  occlusionStride_ = o->stride;
  occlusionRevision_ = revision;
}

void GpuRaycaster::setLabels(const volume::Volume* keep, const render::SliceLabels* overlay, unsigned revision) {
  const volume::Volume* grid = keep ? keep : overlay ? overlay->indices : nullptr;
  const auto* bytes = grid ? std::get_if<volume::VoxelVector<uint8_t>>(&grid->native) : nullptr;
  const auto* shorts = grid ? std::get_if<volume::VoxelVector<uint16_t>>(&grid->native) : nullptr;
  const bool usable = grid && grid->dims == dims_ && (bytes || shorts);
  hasKeep_ = usable && keep;
  hasOverlay_ = usable && overlay && overlay->overlay != render::LabelOverlay::None && !overlay->colors.empty();
  if (hasOverlay_) {  // index k's colour at texel ((k - 1) % 256, (k - 1) / 256), as the shader reads it
    overlay_ = overlay->overlay, labelFill_ = overlay->fill;
    labelCount_ = static_cast<int>(overlay->colors.size());
    const int w = std::min(labelCount_, 256), h = (labelCount_ + 255) / 256;
    std::vector<glm::vec4> texels(static_cast<size_t>(w) * h, glm::vec4(0.0f));
    std::copy(overlay->colors.begin(), overlay->colors.end(), texels.begin());
    labelColorTex_.upload(w, h, 1, GL_RGBA32F, GL_RGBA, GL_FLOAT, texels.data());
    labelColorTex_.setFilter(GL_NEAREST);
  }
  if (!usable || revision == keepRevision_) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of bytes or shorts, any length
  if (bytes)
    keepTex_.upload(dims_.x, dims_.y, dims_.z, GL_R8, GL_RED, GL_UNSIGNED_BYTE, bytes->data());
  else
    keepTex_.upload(dims_.x, dims_.y, dims_.z, GL_R16, GL_RED, GL_UNSIGNED_SHORT, shorts->data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  keepTex_.setFilter(GL_NEAREST);
  labelScale_ = bytes ? 255.0f : 65535.0f;
  keepRevision_ = revision;
}

std::string GpuRaycaster::variantDefines(const render::RenderSettings& s, const render::MarchPlan& plan) const {
  const bool overlay = hasOverlay_ && s.mode == render::Mode::Slicer;
  return render::gpuDefines(s, plan, hasOcclusion_) + (hasKeep_ ? "#define LABEL_MASK\n" : "") +
         (overlay ? "#define LABEL_OVERLAY\n" : "");
}

void GpuRaycaster::uploadBoundTexture() {
  if (boundUploaded_ == volume_) return;
  const volume::Volume bound = volume::voxelSkipBound(*volume_);
  std::vector<glm::vec2> packed(volume_->voxelCount());
  for (size_t i = 0; i < packed.size(); ++i) packed[i] = {volume_->value(i), bound.data[i]};
  boundTex_.upload(dims_.x, dims_.y, dims_.z, GL_RG32F, GL_RG, GL_FLOAT, packed.data());
  boundTex_.setFilter(GL_LINEAR);
  boundUploaded_ = volume_;
}

namespace {
// The pixel rectangle (x0, y0, x1, y1; row 0 at the top) that the (cropped) volume box covers, so that the
// pass shades no pixel whose ray misses it: those are the background either way. False when the eye is
// inside or beside the box's depth range (then every pixel is shaded).
bool boxRect(const render::RenderSettings& s, const render::VolumeCamera& cam, const volume::Geometry& g, glm::vec3 hi,
             int w, int h, glm::ivec4& rect) {
  const glm::vec3 right = glm::normalize(glm::cross(cam.forward, cam.up));
  const float focal = cam.focalPixels(h);
  const float pixel = cam.orthoPixel / cam.zoom;
  const glm::vec3 lo = glm::clamp(s.cropMin, 0.0f, 1.0f) * hi, up = glm::clamp(s.cropMax, 0.0f, 1.0f) * hi;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 c(g.toWorld(glm::dvec3((k & 1) ? up.x : lo.x, (k & 2) ? up.y : lo.y, (k & 4) ? up.z : lo.z)));
    const glm::vec3 v = c - cam.eye();
    const float z = glm::dot(v, cam.forward);
    if (!cam.ortho && z < 1.0f) return false;
    const float u = cam.ortho ? glm::dot(v, right) / pixel : focal * glm::dot(v, right) / z;
    const float t = cam.ortho ? glm::dot(v, cam.up) / pixel : focal * glm::dot(v, cam.up) / z;
    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, -t), y1 = std::max(y1, -t);
  }
  // Pixel centres at (x + 0.5) - w / 2; one pixel of margin for rounding.
  rect = glm::ivec4(std::max(0, static_cast<int>(std::floor(x0 + 0.5f * w)) - 1),
                    std::max(0, static_cast<int>(std::floor(y0 + 0.5f * h)) - 1),
                    std::min(w, static_cast<int>(std::ceil(x1 + 0.5f * w)) + 2),
                    std::min(h, static_cast<int>(std::ceil(y1 + 0.5f * h)) + 2));
  return rect.x < rect.z && rect.y < rect.w;
}
}  // namespace

bool GpuRaycaster::render(const render::RenderSettings& s, const render::VolumeCamera& cam, const tf::TfTable& tf,
                          const tf::TransferFunction2D& tf2d, int w, int h) {
  // The core's plan decides the skipping, as for the CPU; the variant's defines follow from it.
  const render::MarchPlan plan = render::planSkipping(s, tf, boundSkip_, hasBricks_);
  const bool bound = plan.boundJump;
  const int layers = meshLayers_.layers();
  const std::string meshDefine = layers > 0 ? "#define MESH_LAYERS " + std::to_string(layers) + "\n" : "";
  program_.setProlog(variantDefines(s, plan) + meshDefine);  // rebuilds when the variant changes
  const bool peeled = uploadedVolume_ && meshLayers_.peel(s, cam, w, h);
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(s.background.x, s.background.y, s.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!program_.valid() || !uploadedVolume_) {
    gl::Framebuffer::unbind();
    return false;
  }
  if (layers > 0 && !peeled) {
    gl::Framebuffer::unbind();
    return false;
  }
  setDrawUniforms(program_, s, cam, tf, tf2d, w, h, bound);
  // Units 5.. (the volume's textures take 0..4); every layer's sampler gets its own unit, used or not: two samplers
  // of different types on one unit make the draw fail.
  for (int k = 0; k < render::kMaxMeshLayers && layers > 0; ++k) {
    if (k < layers) meshLayers_.bind(k, 5 + 2 * k, 6 + 2 * k);
    program_.set(("meshDepth" + std::to_string(k)).c_str(), 5 + 2 * k);
    program_.set(("meshColor" + std::to_string(k)).c_str(), 6 + 2 * k);
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glm::ivec4 rect;
  // With meshes every pixel may show one; else the pixels whose rays can meet the box.
  const bool scissor = layers == 0 && boxRect(s, cam, geometry_, glm::vec3(dims_) - 1.0f, w, h, rect);
  if (scissor) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, h - rect.w, rect.z - rect.x, rect.w - rect.y);  // GL's rows run bottom-up
  }
  pass_.draw();
  glDisable(GL_SCISSOR_TEST);
  gl::Framebuffer::unbind();
  return true;
}

void GpuRaycaster::setDrawUniforms(const gl::Program& P, const render::RenderSettings& s,
                                   const render::VolumeCamera& cam, const tf::TfTable& tf,
                                   const tf::TransferFunction2D& tf2d, int w, int h, bool bound) {
  tfTex_.upload(static_cast<int>(tf.entries.size()), 1, 1, GL_RGBA32F, GL_RGBA, GL_FLOAT, tf.entries.data());
  tfTex_.setFilter(GL_LINEAR);
  tfTex_.setWrap(GL_CLAMP_TO_EDGE);  // classify1D relies on it for values beyond the TF range
  volumeTex_.setFilter(GL_LINEAR);
  gradientTex_.setFilter(GL_LINEAR);
  occlusionTex_.setFilter(GL_LINEAR);
  if (bound) uploadBoundTexture();
  P.use();
  setFieldUniforms(P, s);
  if (bound)
    boundTex_.bind(0);  // (value, bound): the BOUND_SKIP variants read both with one fetch
  else
    volumeTex_.bind(0);
  gradientTex_.bind(1);
  tfTex_.bind(2);
  occlusionTex_.bind(3);
  brickTex_.bind(4);
  P.set("brickTex", 4);
  keepTex_.bind(13);  // after the mesh layers' 5..12
  P.set("keepTex", 13);
  P.set("labelScale", labelScale_);
  labelColorTex_.bind(14);
  P.set("labelColors", 14);
  P.set("labelCount", labelCount_);
  P.set("labelOverlay", static_cast<int>(overlay_));
  P.set("labelFill", labelFill_);
  P.set("brickCount", glm::vec3(brickCount_));
  P.set("occlusionTex", 3);
  P.set("aoStrength", hasOcclusion_ ? s.aoStrength : 0.0f);
  P.set("occlusionDims", glm::vec3(occlusionDims_));
  P.set("occlusionStride", static_cast<float>(occlusionStride_));
  P.set("gooch", glm::vec4(s.goochBlue, s.goochYellow, s.goochAlpha, s.goochBeta));
  P.set("maxSecond", maxSecond_);
  P.set("volumeTex", 0);
  P.set("voxelScale", bound ? 1.0f : voxelScale_);  // the packed bound texture holds data units
  P.set("gradientTex", 1);
  P.set("tfTex", 2);
  P.set("dims", glm::vec3(dims_));
  P.set("valueMin", tf.lo);
  P.set("valueMax", tf.hi);
  P.set("maxGradient", maxG_);
  {  // classify1D's multiply-add (shaders/lib/raycast.glsl)
    const float n = static_cast<float>(std::max<size_t>(tf.entries.size(), 2));
    const float span = tf.hi - tf.lo;
    const float a = span > 0.0f ? (n - 1.0f) / (n * span) : 0.0f;
    P.set("tfScale", glm::vec2(a, 0.5f / n - tf.lo * a));
  }
  P.set("stepSize", s.step);
  P.set("boundSkipVoxels", static_cast<float>(volume::kBoundSkipVoxels));
  P.set("transparentBelow", std::clamp(tf.transparentBelow(), -1e30f, 1e30f));
  P.set("material", s.material);
  setCameraUniforms(P, cam, geometry_, w, h);
  setWidgetUniforms(P, tf2d);
}

bool GpuRaycaster::trace(const render::RenderSettings& s, const render::VolumeCamera& cam, const tf::TfTable& tf,
                         const tf::TransferFunction2D& tf2d, int w, int h, glm::ivec2 px, render::RayTrace& out) {
  const render::MarchPlan plan = render::planSkipping(s, tf, boundSkip_, hasBricks_);
  traceProgram_.setProlog(variantDefines(s, plan) + "#define TRACE\n");
  if (!traceProgram_.valid() || !uploadedVolume_) return false;
  // N: every sample of the longest ray through the box (the diagonal over the step), and one texel more.
  const float step = marchStep(s);
  const int n = static_cast<int>(glm::length(glm::vec3(dims_)) / step) + 2;
  traceFbo_.resize(2 * n + 1, 1);
  traceFbo_.bind();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  traceProgram_.use();
  setDrawUniforms(traceProgram_, s, cam, tf, tf2d, w, h, plan.boundJump);
  traceProgram_.set("tracePixel", glm::vec2(px));
  traceProgram_.set("traceSamples", n);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  pass_.draw();
  std::vector<glm::vec4> texels(static_cast<size_t>(2 * n + 1));
  glReadPixels(0, 0, 2 * n + 1, 1, GL_RGBA, GL_FLOAT, texels.data());
  gl::Framebuffer::unbind();
  out = render::RayTrace{};
  out.ray = cam.ray(static_cast<float>(px.x), static_cast<float>(px.y), w, h);
  out.step = step;
  const glm::vec4 stop = texels[2 * n];
  const int count = std::min(static_cast<int>(stop.z), n);
  for (int k = 0; k < count; ++k) {
    render::RaySample r;
    r.t = texels[k].x;
    r.p = out.ray.origin + r.t * out.ray.direction;
    r.value = texels[k].y;
    r.alpha = texels[k].z;
    r.gradient = texels[k].w;
    r.acc = texels[n + k];
    out.samples.push_back(r);
  }
  static constexpr render::RayStop kStops[] = {render::RayStop::LeftBox, render::RayStop::EarlyTermination,
                                               render::RayStop::Hit, render::RayStop::Max};
  out.stop = stop.w > 0.0f ? kStops[std::clamp(static_cast<int>(stop.x), 0, 3)] : render::RayStop::Missed;
  out.stopT = stop.y;
  if (!out.samples.empty()) out.color = out.samples.back().acc;
  return true;
}

render::Image GpuRaycaster::readImage() const {
  render::Image img;
  img.width = fbo_.width();
  img.height = fbo_.height();
  const auto px = fbo_.readRgba();
  img.pixels.resize(static_cast<size_t>(img.width) * img.height);
  for (size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = glm::vec4(px[4 * i], px[4 * i + 1], px[4 * i + 2], px[4 * i + 3]) / 255.0f;
  return img;
}

}  // namespace vislab::app
