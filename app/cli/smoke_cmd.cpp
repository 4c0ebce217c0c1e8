#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/smoke/solver.h"
#include "vislab/util/error.h"
#include "vislab/vector/vector_field.h"

namespace vislab::cli {

namespace {
vector::VectorGrid velocityOf(const smoke::SmokeSolver& s) {
  vector::VectorGrid v(s.velocityX().width, s.velocityX().height);
  for (size_t i = 0; i < v.data.size(); ++i) v.data[i] = {s.velocityX().data[i], s.velocityY().data[i]};
  return v;
}
// (H, W, 2) float32: (vx, vy) per cell, rows = y.
void writeVectorNpy(const std::string& path, const vector::VectorGrid& v) {
  io::writeNpy(path, {static_cast<size_t>(v.height), static_cast<size_t>(v.width), 2}, &v.data[0].x);
}
}  // namespace

void addSmokeCommand(CLI::App& app, Runner& run) {
  struct Opts {
    int dim = 64, repeat = 0;
    long steps = 100;
    std::string field = "density", out;
    float dt = 0.4f, viscosity = 0.001f;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("smoke", "Run the smoke simulation with scripted, deterministic stirring");
  sub->add_option("--dim", o->dim, "grid size n (even, 16..512; default 64)");
  sub->add_option("--steps", o->steps, "number of steps (default 100)");
  sub->add_option("--field", o->field,
                  "density | velocity ((H, W, 2): vx, vy) | speed | vorticity (dvy/dx - dvx/dy) | force | divergence "
                  "(default density)");
  sub->add_option("--time-step", o->dt, "dt (default 0.4)");
  sub->add_option("--viscosity", o->viscosity, "viscosity (default 0.001)");
  sub->add_option("--out", o->out, "output .npy (float32, rows = y)")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      if (o->dim < 16 || o->dim > 512 || o->dim % 2)
        throw Error("--dim " + std::to_string(o->dim), "must be even, 16..512");
      if (o->steps < 0 || o->steps > 10000000) throw Error("--steps " + std::to_string(o->steps), "must be 0..10^7");
      if (!(o->dt > 0.0f && o->dt <= 10.0f)) throw Error("--time-step", "must be in (0, 10]");
      if (!(o->viscosity >= 0.0f && o->viscosity <= 10.0f)) throw Error("--viscosity", "must be in [0, 10]");
      smoke::SmokeField which = smoke::SmokeField::Density;
      const bool vectors = o->field == "velocity" || o->field == "vorticity";
      if (o->field == "speed")
        which = smoke::SmokeField::VelocityMagnitude;
      else if (o->field == "force")
        which = smoke::SmokeField::ForceMagnitude;
      else if (o->field == "divergence")
        which = smoke::SmokeField::Divergence;
      else if (o->field != "density" && !vectors)
        throw Error("--field " + o->field, "choose density, velocity, speed, vorticity, force or divergence");
      smoke::SmokeParams p;
      p.dim = o->dim;
      p.timeStep = o->dt;
      p.viscosity = o->viscosity;
      field::ScalarGrid result;
      vector::VectorGrid velocity;
      timedRepeat("smoke", o->repeat, [&] {
        smoke::SmokeSolver s(p);
        for (long i = 0; i < o->steps; ++i) {
          smoke::scriptedStir(s, i);
          s.step();
        }
        result = s.scalarField(which);
        velocity = velocityOf(s);
      });
      if (o->field == "velocity")
        writeVectorNpy(o->out, velocity);
      else
        io::writeGridNpy(o->out, o->field == "vorticity" ? vector::vorticity(velocity) : result);
    };
  });
}

}  // namespace vislab::cli
