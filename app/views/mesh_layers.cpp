#include "views/mesh_layers.h"

#include <algorithm>
#include <cmath>

#include "views/raycast_uniforms.h"

namespace vislab::app {

MeshLayers::MeshLayers(const std::string& shaderRoot)
    : program_("mesh layers", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/mesh_layer.vert"}, {GL_FRAGMENT_SHADER, "shaders/mesh_layer.frag"}}) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &depthBuffer_);
  glGenTextures(render::kMaxMeshLayers, depthTex_);
  glGenTextures(render::kMaxMeshLayers, colorTex_);
}

MeshLayers::~MeshLayers() {
  release();
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &depthBuffer_);
  glDeleteTextures(render::kMaxMeshLayers, depthTex_);
  glDeleteTextures(render::kMaxMeshLayers, colorTex_);
}

void MeshLayers::release() {
  for (const Buffers& b : buffers_) {
    glDeleteVertexArrays(1, &b.vao);
    glDeleteBuffers(1, &b.vbo);
    glDeleteBuffers(1, &b.ebo);
  }
  buffers_.clear();
}

void MeshLayers::setMeshes(const render::SceneMeshes* m, unsigned revision) {
  const bool same = (m == nullptr) == (meshes_ == nullptr) && revision == revision_;
  meshes_ = m;  // its colours and opacities are read at each peel
  if (same) return;
  release();
  revision_ = revision;
  if (!m || m->empty()) return;
  for (int i = 0; i < static_cast<int>(m->meshes().size()); ++i) {
    if (!m->meshes()[static_cast<size_t>(i)].mesh) {
      buffers_.push_back({});
      continue;
    }
    const surface::Mesh& mesh = m->mesh(i);
    const auto& normals = m->normals(i);
    Buffers b;
    std::vector<float> interleaved(mesh.vertices.size() * 6);  // position, normal
    for (size_t k = 0; k < mesh.vertices.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        interleaved[6 * k + c] = mesh.vertices[k][c];
        interleaved[6 * k + 3 + c] = k < normals.size() ? normals[k][c] : 0.0f;
      }
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vbo);
    glGenBuffers(1, &b.ebo);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(mesh.triangles[0])),
                 mesh.triangles.data(), GL_STATIC_DRAW);
    b.indices = static_cast<int>(mesh.triangles.size() * 3);
    glBindVertexArray(0);
    buffers_.push_back(b);
  }
}

int MeshLayers::layers() const {
  return meshes_ && !meshes_->empty() ? meshes_->layersNeeded() : 0;
}

void MeshLayers::resize(int w, int h) {
  if (w == w_ && h == h_) return;
  w_ = w, h_ = h;
  const auto alloc = [&](unsigned tex, GLenum internal, GLenum format) {
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  };
  for (int k = 0; k < render::kMaxMeshLayers; ++k) {
    alloc(depthTex_[k], GL_R32F, GL_RED);
    alloc(colorTex_[k], GL_RGBA32F, GL_RGBA);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
}

namespace {
// The distances along the view that the depth buffer spans: the meshes' bounding sphere, from just in front of
// the eye (a mesh around the eye is cut where it is nearer than 1e-4 of the sphere) to its far side.
glm::vec2 depthRangeOf(const render::SceneMeshes& m, const render::VolumeCamera& cam) {
  const glm::vec3 centre = 0.5f * (m.lo() + m.hi());
  const float r = 0.5f * glm::length(m.hi() - m.lo()) + 1e-6f;
  const float z = glm::dot(centre - cam.eye(), cam.forward), lo = z - 1.001f * r, hi = z + 1.001f * r;
  if (cam.ortho) return {lo, hi};  // rays start on the eye's plane: t < 0 is discarded by the shader
  const float nearLimit = 1e-4f * r;
  return {std::max(lo, nearLimit), std::max(hi, 2.0f * nearLimit)};
}
}  // namespace

bool MeshLayers::peel(const render::RenderSettings& s, const render::VolumeCamera& cam, int w, int h) {
  const int n = layers();
  if (n == 0) return true;
  if (!program_.valid() && !built_) program_.rebuild();  // built on first use; a failed build is not retried per frame
  built_ = true;
  if (!program_.valid()) return false;
  resize(std::max(w, 1), std::max(h, 1));
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
  glViewport(0, 0, w_, h_);
  program_.use();
  setFieldUniforms(program_, s);
  setCameraUniforms(program_, cam, volume::Geometry{}, w, h);
  program_.set("gooch", glm::vec4(s.goochBlue, s.goochYellow, s.goochAlpha, s.goochBeta));
  program_.set("material", s.material);
  program_.set("depthRange", depthRangeOf(*meshes_, cam));
  program_.set("separation", meshes_->separation());
  program_.set("previousDepth", 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  const GLenum drawBuffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  for (int k = 0; k < n; ++k) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colorTex_[k], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, depthTex_[k], 0);
    glDrawBuffers(2, drawBuffers);
    const float none[4] = {0.0f, 0.0f, 0.0f, 0.0f}, far[4] = {1e30f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, none);
    glClearBufferfv(GL_COLOR, 1, far);
    glClear(GL_DEPTH_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, k > 0 ? depthTex_[k - 1] : 0);
    program_.set("peelLayer", k);
    for (size_t i = 0; i < buffers_.size(); ++i) {
      const render::SceneMesh& m = meshes_->meshes()[i];
      if (buffers_[i].indices == 0) continue;
      program_.set("meshColor", m.color);
      program_.set("meshOpacity", m.opacity);
      glBindVertexArray(buffers_[i].vao);
      glDrawElements(GL_TRIANGLES, buffers_[i].indices, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return true;
}

void MeshLayers::bind(int k, int depthUnit, int colorUnit) const {
  glActiveTexture(GL_TEXTURE0 + depthUnit);
  glBindTexture(GL_TEXTURE_2D, depthTex_[k]);
  glActiveTexture(GL_TEXTURE0 + colorUnit);
  glBindTexture(GL_TEXTURE_2D, colorTex_[k]);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace vislab::app
