#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/smoke/solver.h"
#include "vislab/util/error.h"

namespace vislab::cli {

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
  sub->add_option("--field", o->field, "density | velocity | force | divergence (default density)");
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
      smoke::SmokeField which;
      if (o->field == "density")
        which = smoke::SmokeField::Density;
      else if (o->field == "velocity")
        which = smoke::SmokeField::VelocityMagnitude;
      else if (o->field == "force")
        which = smoke::SmokeField::ForceMagnitude;
      else if (o->field == "divergence")
        which = smoke::SmokeField::Divergence;
      else
        throw Error("--field " + o->field, "choose density, velocity, force or divergence");
      smoke::SmokeParams p;
      p.dim = o->dim;
      p.timeStep = o->dt;
      p.viscosity = o->viscosity;
      field::ScalarGrid result;
      timedRepeat("smoke", o->repeat, [&] {
        smoke::SmokeSolver s(p);
        for (long i = 0; i < o->steps; ++i) {
          smoke::scriptedStir(s, i);
          s.step();
        }
        result = s.scalarField(which);
      });
      io::writeGridNpy(o->out, result);
    };
  });
}

}  // namespace vislab::cli
