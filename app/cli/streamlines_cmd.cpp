// vislab streamlines field.npy --seeds ... --out lines.json|lines.svg: streamlines of a (H, W, 2) vector field.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/vector/even_streamlines.h"
#include "vislab/vector/streamlines.h"

namespace vislab::cli {

namespace {
struct StreamlineOpts {
  std::string field, seeds, integrator = "rk4", direction = "forward", unit = "length", out;
  vector::StreamlineOptions o;
  int repeat = 0;
};

// A seeds file: {"seeds": [[x, y], ...]} (or a bare list of points). A word that names no file was meant as one
// of the other forms: the error lists them.
std::vector<glm::vec2> seedsFromFile(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw Error("--seeds " + path, "expected rake:x0,y0,x1,y1,N, grid:NxM, even:D or a seeds .json file (none there)");
  const auto bytes = io::readFileBytes(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.begin(), bytes.end());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("not valid JSON: ") + e.what());
  }
  const nlohmann::json& list = j.is_object() && j.contains("seeds") ? j["seeds"] : j;
  if (!list.is_array()) throw Error(path, "expected {\"seeds\": [[x, y], ...]}");
  std::vector<glm::vec2> out;
  for (const auto& p : list) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw Error(path, "each seed is [x, y]");
    out.push_back({p[0].get<float>(), p[1].get<float>()});
  }
  return out;
}

// even:D, the separation of evenly spaced lines in cells.
float evenSeparation(const std::string& text) {
  char* end = nullptr;
  const float d = std::strtof(text.c_str() + 5, &end);
  if (end == text.c_str() + 5 || *end != '\0' || !(d >= 0.5f && d <= 1000.0f))
    throw Error("--seeds " + text, "expected even:D with D the separation in cells, 0.5..1000");
  return d;
}

void checkOptions(const vector::StreamlineOptions& o) {
  if (!(o.step > 0.0f && o.step <= 1000.0f)) throw Error("--step " + std::to_string(o.step), "must be in (0, 1000]");
  if (!(o.maxLength > 0.0f)) throw Error("--max-length", "must be > 0");
  if (o.maxSteps < 1 || o.maxSteps > 10000000) throw Error("--max-steps", "must be in 1..10^7");
  if (!(o.terminalSpeed >= 0.0f)) throw Error("--terminal-speed", "must be >= 0");
}

void runStreamlines(StreamlineOpts& s) {
  vector::StreamlineOptions& o = s.o;
  o.integrator = enumOption<vector::Integrator>(vector::integratorNames(), "--integrator", s.integrator);
  o.direction = enumOption<vector::Direction>(vector::directionNames(), "--direction", s.direction);
  o.unit = enumOption<vector::StepUnit>(vector::stepUnitNames(), "--step-unit", s.unit);
  checkOptions(o);
  const std::string ext = io::detail::extensionOf(s.out);
  if (ext != ".json" && ext != ".svg") throw Error("--out " + s.out, "write .json or .svg");
  const io::NpyArray a = io::readNpy(s.field);
  const vector::VectorGrid v = vector::fromArray(a.shape, a.data, s.field);
  std::vector<vector::Streamline> lines;
  if (s.seeds.rfind("even:", 0) == 0) {  // evenly spaced: seeded by the lines themselves, both ways
    vector::EvenSpacing e;
    e.separation = evenSeparation(s.seeds);
    timedRepeat("streamlines", s.repeat, [&] { lines = vector::evenlySpacedStreamlines(v, o, e); });
  } else {
    const auto seeds = s.seeds.rfind("rake:", 0) == 0 || s.seeds.rfind("grid:", 0) == 0
                           ? vector::parseSeeds(s.seeds, v.width, v.height)
                           : seedsFromFile(s.seeds);
    timedRepeat("streamlines", s.repeat, [&] { lines = vector::traceStreamlines(v, seeds, o); });
  }
  const std::string text =
      ext == ".json" ? vector::streamlinesJson(lines) : vector::streamlinesSvg(lines, v.width, v.height);
  io::writeFileAtomic(s.out, text.data(), text.size());
}
}  // namespace

void addStreamlinesCommand(CLI::App& app, Runner& run) {
  auto s = std::make_shared<StreamlineOpts>();
  auto* sub = app.add_subcommand("streamlines",
                                 "Streamlines of a (H, W, 2) vector field (vislab smoke --field "
                                 "velocity writes one); positions in cells, centres at integers");
  sub->add_option("field", s->field, "FIELD.npy, float (H, W, 2): (vx, vy) per cell")->required();
  sub->add_option("--seeds", s->seeds,
                  "rake:x0,y0,x1,y1,N (both ends included) | grid:NxM | seeds.json | even:D (evenly spaced lines D "
                  "cells apart, Jobard and Lefer 1997; both directions)")
      ->required();
  sub->add_option("--integrator", s->integrator, "euler | rk2 | rk4 | rk45 (default rk4)");
  sub->add_option("--step", s->o.step, "step size (default 0.2): cells of arc length, or time with --step-unit time");
  sub->add_option("--step-unit", s->unit, "length (over v / |v|, as vtkStreamTracer) | time (default length)");
  sub->add_option("--max-length", s->o.maxLength, "stop after this arc length in cells (default 1000)");
  sub->add_option("--max-steps", s->o.maxSteps, "stop after this many steps (default 2000)");
  sub->add_option("--terminal-speed", s->o.terminalSpeed, "stop where |v| is below this (default 1e-6)");
  sub->add_option("--direction", s->direction, "forward | backward | both (default forward)");
  sub->add_flag("--periodic", s->o.periodic, "the field wraps (the smoke's domain); lines are unwrapped");
  sub->add_option("--tolerance", s->o.tolerance, "rk45: largest local error per step, cells (default 1e-6)");
  sub->add_option("--repeat", s->repeat, "trace N more times and print the median time");
  sub->add_option("--out", s->out,
                  "lines.json {\"streamlines\": [{\"seed\": [x, y], \"points\": [[x, y], ...]}, ...]} or lines.svg")
      ->required();
  sub->callback([s, &run] { run = [s] { runStreamlines(*s); }; });
}

}  // namespace vislab::cli
