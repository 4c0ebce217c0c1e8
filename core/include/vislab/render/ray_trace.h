#pragma once
// One ray of the CPU ray caster recorded sample by sample: what the ray inspector plots and `vislab render
// --trace-pixel` writes. The recording is a template parameter of the per-mode functions, so the renders
// without it compile to the same code as before (render/raycaster.cpp).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/raycaster.h"

namespace vislab::render {

// Why a ray stopped: it left the (cropped, clipped) box, its opacity passed the early-termination threshold,
// it hit the iso-surface (or the slicer's plane), MIP reached the volume's maximum, it missed the box, or an opaque
// mesh ended it (Scene::meshes).
enum class RayStop { LeftBox, EarlyTermination, Hit, Max, Missed, Mesh };
const char* rayStopName(RayStop s);  // "left-box", "early-termination", "hit", "max", "missed", "mesh"

struct RaySample {
  float t = 0.0f;              // along the ray from its origin, world units (voxels)
  glm::vec3 p{0.0f};           // position, world units
  float value = 0.0f;          // the interpolated sample
  glm::vec4 tf{0.0f};          // the TF's colour and opacity (1D or 2D); zero where the mode has no TF
  float alpha = 0.0f;          // opacity after the illustration factor and the step's correction
  glm::vec4 acc{0.0f};         // after this sample: accumulated premultiplied colour and opacity (MIP: the
                               // running maximum as grey, average: the running mean)
  float gradient = 0.0f;       // gradient magnitude (world units), recorded in every mode, shaded or not
  glm::vec3 terms{0.0f};       // shading: ambient, diffuse and specular factors (Gooch: the warm share t, 0, 0)
  float weight = 1.0f;         // MIDA's beta (1 elsewhere)
  bool skippedBefore = false;  // the first sample after a span the empty-space skipping jumped over
};

struct RaySpan {
  float from = 0.0f, to = 0.0f;  // t of the skipped span
};

// A surface of the scene's meshes the ray composited, between the samples in depth order.
struct RayMeshHit {
  float t = 0.0f;         // along the ray, as the samples' t
  int mesh = 0;           // which of Scene::meshes
  glm::vec4 color{0.0f};  // its lit colour, premultiplied, and opacity
  glm::vec4 acc{0.0f};    // the accumulated colour and opacity after it
};

struct RayTrace {
  Ray ray;
  float t0 = 0.0f, t1 = 0.0f;  // the visible range
  float step = 1.0f;
  std::vector<RaySample> samples;
  std::vector<RaySpan> skipped;
  std::vector<RayMeshHit> meshes;  // the surfaces met, nearest first (a compositing mode's samples behind one carry
                                   // the accumulation over it; MIP's and the average's each part its own)
  std::vector<float> bisection;    // iso: t of each bisection midpoint, in order
  float bracketLo = -1.0f, bracketHi = -1.0f;  // iso: the step the crossing lies in
  RayStop stop = RayStop::Missed;
  float stopT = 0.0f;
  glm::vec4 color{0.0f};  // what castRay returns for this ray
};

// castRay with a recorder: the same samples, the same result.
RayTrace traceRay(const Scene& scene, const RenderSettings& s, const Ray& ray, float jitter);

// CSV: the header t,x,y,z,value,r,g,b,a,alpha,acc_r,acc_g,acc_b,acc_a,gradient,skipped, one row per sample,
// then "# mesh: <index> at t=<t> color=r,g,b,a" for each surface met and "# stop: <reason> at t=<t>".
std::string rayTraceCsv(const RayTrace& trace);
// JSON: {"ray": {...}, "samples": [...], "skipped": [[from, to], ...], "meshes": [{"t", "mesh", "color", "acc"}],
// "bisection": [...], "stop": ..., ...}.
std::string rayTraceJson(const RayTrace& trace);

}  // namespace vislab::render
