// A recorded ray as text: CSV for spreadsheets and scripts, JSON with the spans and the bisection as well.
#include "vislab/render/ray_trace.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace vislab::render {

const char* rayStopName(RayStop s) {
  switch (s) {
    case RayStop::LeftBox:
      return "left-box";
    case RayStop::EarlyTermination:
      return "early-termination";
    case RayStop::Hit:
      return "hit";
    case RayStop::Max:
      return "max";
    case RayStop::Missed:
      return "missed";
    case RayStop::Mesh:
      return "mesh";
  }
  return "missed";
}

std::string rayTraceCsv(const RayTrace& trace) {
  std::string out = "t,x,y,z,value,r,g,b,a,alpha,acc_r,acc_g,acc_b,acc_a,gradient,skipped\n";
  char line[512];
  for (const RaySample& s : trace.samples) {
    // %.9g: every float as it is (9 significant digits round-trip a float).
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d\n",
                  s.t, s.p.x, s.p.y, s.p.z, s.value, s.tf.x, s.tf.y, s.tf.z, s.tf.w, s.alpha, s.acc.x, s.acc.y, s.acc.z,
                  s.acc.w, s.gradient, s.skippedBefore ? 1 : 0);
    out += line;
  }
  for (const RayMeshHit& m : trace.meshes) {
    std::snprintf(line, sizeof line, "# mesh: %d at t=%.9g color=%.9g,%.9g,%.9g,%.9g\n", m.mesh, m.t, m.color.x,
                  m.color.y, m.color.z, m.color.w);
    out += line;
  }
  std::snprintf(line, sizeof line, "# stop: %s at t=%.9g\n", rayStopName(trace.stop), trace.stopT);
  return out + line;
}

std::string rayTraceJson(const RayTrace& trace) {
  using nlohmann::json;
  auto v3 = [](glm::vec3 v) { return json::array({v.x, v.y, v.z}); };
  auto v4 = [](glm::vec4 v) { return json::array({v.x, v.y, v.z, v.w}); };
  json samples = json::array(), skipped = json::array();
  for (const RaySample& s : trace.samples)
    samples.push_back({{"t", s.t},
                       {"p", v3(s.p)},
                       {"value", s.value},
                       {"tf", v4(s.tf)},
                       {"alpha", s.alpha},
                       {"acc", v4(s.acc)},
                       {"gradient", s.gradient},
                       {"terms", v3(s.terms)},
                       {"weight", s.weight},
                       {"skipped", s.skippedBefore}});
  for (const RaySpan& s : trace.skipped) skipped.push_back(json::array({s.from, s.to}));
  json meshes = json::array();
  for (const RayMeshHit& m : trace.meshes)
    meshes.push_back({{"t", m.t}, {"mesh", m.mesh}, {"color", v4(m.color)}, {"acc", v4(m.acc)}});
  json j = {{"ray", {{"origin", v3(trace.ray.origin)}, {"direction", v3(trace.ray.direction)}}},
            {"t0", trace.t0},
            {"t1", trace.t1},
            {"step", trace.step},
            {"samples", samples},
            {"skipped", skipped},
            {"meshes", meshes},
            {"bisection", trace.bisection},
            {"stop", rayStopName(trace.stop)},
            {"stop_t", trace.stopT},
            {"color", v4(trace.color)}};
  if (trace.bracketLo >= 0.0f) j["bracket"] = json::array({trace.bracketLo, trace.bracketHi});
  return j.dump(1) + "\n";
}

}  // namespace vislab::render
