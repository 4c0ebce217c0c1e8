// vislab smoke: the simulation headless, its last field or (--every K) a series of frames.
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/smoke/solver.h"
#include "vislab/util/error.h"
#include "vislab/vector/vector_field.h"

namespace vislab::cli {

namespace {
struct SmokeOpts {
  int dim = 64, repeat = 0;
  long steps = 100, every = 0;
  std::string field = "density", out;
  float dt = 0.4f, viscosity = 0.001f;
};

vector::VectorGrid velocityOf(const smoke::SmokeSolver& s) {
  vector::VectorGrid v(s.velocityX().width, s.velocityX().height);
  for (size_t i = 0; i < v.data.size(); ++i) v.data[i] = {s.velocityX().data[i], s.velocityY().data[i]};
  return v;
}
// (H, W, 2) float32: (vx, vy) per cell, rows = y.
void writeVectorNpy(const std::string& path, const vector::VectorGrid& v) {
  io::writeNpy(path, {static_cast<size_t>(v.height), static_cast<size_t>(v.width), 2}, &v.data[0].x);
}

// The field --field names, as floats: (H, W), or (H, W, 2) for the velocity.
std::vector<float> fieldOf(const smoke::SmokeSolver& s, const std::string& field, std::vector<size_t>& shape) {
  const size_t n = static_cast<size_t>(s.dim());
  if (field == "velocity") {
    const vector::VectorGrid v = velocityOf(s);
    shape = {n, n, 2};
    return std::vector<float>(&v.data[0].x, &v.data[0].x + 2 * v.data.size());
  }
  shape = {n, n};
  if (field == "vorticity") return vector::vorticity(velocityOf(s)).data;
  const smoke::SmokeField which = field == "speed"        ? smoke::SmokeField::VelocityMagnitude
                                  : field == "force"      ? smoke::SmokeField::ForceMagnitude
                                  : field == "divergence" ? smoke::SmokeField::Divergence
                                                          : smoke::SmokeField::Density;
  return s.scalarField(which).data;
}

void checkOptions(const SmokeOpts& o) {
  if (o.dim < 16 || o.dim > 512 || o.dim % 2) throw Error("--dim " + std::to_string(o.dim), "must be even, 16..512");
  if (o.steps < 0 || o.steps > 10000000) throw Error("--steps " + std::to_string(o.steps), "must be 0..10^7");
  if (!(o.dt > 0.0f && o.dt <= 10.0f)) throw Error("--time-step", "must be in (0, 10]");
  if (!(o.viscosity >= 0.0f && o.viscosity <= 10.0f)) throw Error("--viscosity", "must be in [0, 10]");
  if (o.every < 0 || (o.every > 0 && o.every > o.steps))
    throw Error("--every " + std::to_string(o.every), "must be 1..--steps (a frame every K steps)");
  for (const char* f : {"density", "velocity", "speed", "vorticity", "force", "divergence"})
    if (o.field == f) return;
  throw Error("--field " + o.field, "choose density, velocity, speed, vorticity, force or divergence");
}

// --every K into a folder: density_<step>.npy (H, W) and velocity_<step>.npy (H, W, 2) after every K steps, numbered
// by the step (a series whose times are the steps: 'DIR/density_%06d.npy'); into a .npy: (T, H, W[, 2]) of --field.
void writeSeries(const SmokeOpts& o, const smoke::SmokeParams& p) {
  namespace fs = std::filesystem;
  const bool folder = !o.out.empty() && (o.out.back() == '/' || fs::is_directory(o.out));
  if (folder) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (!fs::is_directory(o.out)) throw Error("--out " + o.out, "cannot create the folder");
  } else if (io::detail::extensionOf(o.out) != ".npy") {
    throw Error("--out " + o.out, "with --every: a folder/ (density and velocity frames) or a (T, H, W) .npy");
  }
  smoke::SmokeSolver s(p);
  std::vector<float> stack;
  std::vector<size_t> shape;
  size_t frames = 0;
  for (long i = 0; i < o.steps; ++i) {
    smoke::scriptedStir(s, i);
    s.step();
    if ((i + 1) % o.every) continue;
    ++frames;
    char number[24];
    std::snprintf(number, sizeof number, "%06ld", i + 1);
    if (folder) {
      io::writeGridNpy((fs::path(o.out) / ("density_" + std::string(number) + ".npy")).string(), s.density());
      writeVectorNpy((fs::path(o.out) / ("velocity_" + std::string(number) + ".npy")).string(), velocityOf(s));
      continue;
    }
    const std::vector<float> f = fieldOf(s, o.field, shape);
    stack.insert(stack.end(), f.begin(), f.end());
  }
  if (!folder) {
    shape.insert(shape.begin(), frames);
    io::writeNpy(o.out, shape, stack.data());
  }
  std::printf("smoke: %zu frames (every %ld of %ld steps) to %s\n", frames, o.every, o.steps, o.out.c_str());
}

void runSmoke(const SmokeOpts& o) {
  checkOptions(o);
  smoke::SmokeParams p;
  p.dim = o.dim;
  p.timeStep = o.dt;
  p.viscosity = o.viscosity;
  if (o.every > 0) return writeSeries(o, p);
  std::vector<float> result;
  std::vector<size_t> shape;
  timedRepeat("smoke", o.repeat, [&] {
    smoke::SmokeSolver s(p);
    for (long i = 0; i < o.steps; ++i) {
      smoke::scriptedStir(s, i);
      s.step();
    }
    result = fieldOf(s, o.field, shape);
  });
  io::writeNpy(o.out, shape, result.data());
}
}  // namespace

void addSmokeCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<SmokeOpts>();
  auto* sub = app.add_subcommand("smoke", "Run the smoke simulation with scripted, deterministic stirring");
  sub->add_option("--dim", o->dim, "grid size n (even, 16..512; default 64)");
  sub->add_option("--steps", o->steps, "number of steps (default 100)");
  sub->add_option("--field", o->field,
                  "density | velocity ((H, W, 2): vx, vy) | speed | vorticity (dvy/dx - dvx/dy) | force | divergence "
                  "(default density)");
  sub->add_option("--time-step", o->dt, "dt (default 0.4)");
  sub->add_option("--viscosity", o->viscosity, "viscosity (default 0.001)");
  sub->add_option("--every", o->every,
                  "K: a frame after every K steps: into a folder/ density_<step>.npy and velocity_<step>.npy, or "
                  "into one .npy of (T, H, W) (velocity: (T, H, W, 2)) of --field");
  sub->add_option("--out", o->out, "output .npy (float32, rows = y); with --every also a folder/")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] { run = [o] { runSmoke(*o); }; });
}

}  // namespace vislab::cli
