// A recorded 2D series replayed in the lab (model/field_series.h, LabModel::advanceReplay): frames written by hand as
// `vislab smoke --every` writes them, each put into the solver as recorded, stepped by the Timeline's rate, a (T, H,
// W) stack, a folder opened as a replay, and a bad spec said and left for the live simulation.
#include <doctest/doctest.h>

#include <filesystem>

#include "model/field_series.h"
#include "model/lab_model.h"
#include "vislab/io/npy.h"

using namespace vislab::app;
namespace fs = std::filesystem;
namespace io = vislab::io;

namespace {
// Frames at steps 2, 4, 6 of a 16 x 16 grid: density k everywhere, velocity (k, -k) (k = 1, 2, 3).
fs::path recording() {
  const fs::path d = fs::temp_directory_path() / "vislab_replay";
  fs::remove_all(d);
  fs::create_directories(d);
  for (int k = 1; k <= 3; ++k) {
    char name[32];
    std::vector<float> rho(16 * 16, static_cast<float>(k)), v(16 * 16 * 2);
    for (size_t i = 0; i < 16 * 16; ++i) v[2 * i] = static_cast<float>(k), v[2 * i + 1] = -static_cast<float>(k);
    std::snprintf(name, sizeof name, "density_%06d.npy", 2 * k);
    io::writeNpy((d / name).string(), {16, 16}, rho.data());
    std::snprintf(name, sizeof name, "velocity_%06d.npy", 2 * k);
    io::writeNpy((d / name).string(), {16, 16, 2}, v.data());
  }
  return d;
}
}  // namespace

TEST_CASE("replay: a recorded folder's frames go into the solver as recorded, stepped by the Timeline") {
  const fs::path d = recording();
  CHECK(fileKind(d.string()) == FileKind::Replay);
  LabModel m;
  m.openFile(d.string());
  CHECK(m.state.simulation.replay == d.string());
  m.advance(0.0);
  REQUIRE(m.replay.size() == 3);
  CHECK(m.replay.steps == std::vector<long>{2, 4, 6});
  CHECK(m.solver.dim() == 16);  // the recording's grid, not the session's 64
  CHECK(m.solver.steps() == 2);
  CHECK(m.solver.density().at(3, 5) == 1.0f);
  CHECK(m.solver.velocityY().at(3, 5) == -1.0f);
  m.state.timeline.playing = true;
  m.state.timeline.framesPerSecond = 10.0f;
  m.advance(0.1);  // one frame's time: the next frame
  CHECK(m.state.simulation.replayFrame == 1);
  CHECK(m.solver.density().at(0, 0) == 2.0f);
  CHECK(m.solver.velocityX().at(15, 15) == 2.0f);
  CHECK(m.solver.steps() == 4);
  const double before = m.solver.totalDensity();
  m.state.timeline.playing = false;
  m.advance(1.0);  // paused: the frame stays, and the simulation does not step it
  CHECK(m.solver.totalDensity() == before);
  // Live again: the simulation goes on from the frame shown.
  m.state.simulation.replay.clear();
  m.state.simulation.params.dim = 16;
  m.advance(1.0 / 60.0);
  CHECK(m.solver.steps() > 4);
}

TEST_CASE("replay: a (T, H, W) stack, a velocity stack, and a bad spec said and left") {
  const fs::path d = fs::temp_directory_path() / "vislab_replay_stack";
  fs::create_directories(d);
  std::vector<float> stack(2 * 16 * 16);
  for (size_t i = 0; i < stack.size(); ++i) stack[i] = i < 256 ? 0.5f : 7.0f;
  io::writeNpy((d / "rho.npy").string(), {2, 16, 16}, stack.data());
  const FieldSeries s = openFieldSeries((d / "rho.npy").string());
  REQUIRE(s.size() == 2);
  vislab::smoke::SmokeSolver solver;
  loadFieldFrame(s, 1, solver);
  CHECK(solver.density().at(4, 4) == 7.0f);
  CHECK(solver.velocityX().at(4, 4) == 0.0f);
  std::vector<float> flat(16 * 16);
  io::writeNpy((d / "flat.npy").string(), {16, 16}, flat.data());
  LabModel m;
  m.state.simulation.replay = (d / "flat.npy").string();
  m.advance(0.0);
  CHECK(m.state.simulation.replay.empty());  // refused: the live simulation runs
  CHECK(m.message.find("a replay .npy is (T, H, W) density or (T, H, W, 2) velocity") != std::string::npos);
  m.state.simulation.replay = (d / "missing").string();
  m.advance(0.0);
  CHECK(m.state.simulation.replay.empty());
}
