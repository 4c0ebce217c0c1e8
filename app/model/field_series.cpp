#include "model/field_series.h"

#include <filesystem>

#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
namespace fs = std::filesystem;

// The twin of a frame's file: velocity_000020.npy <-> density_000020.npy ("" where it is not there).
std::string twin(const std::string& path, const std::string& from, const std::string& to) {
  const fs::path p(path);
  const std::string name = p.filename().string();
  if (name.rfind(from, 0) != 0) return "";
  const fs::path other = p.parent_path() / (to + name.substr(from.size()));
  return fs::exists(other) ? other.string() : "";
}

FieldSeries stackSeries(const std::string& spec) {
  FieldSeries s;
  s.source = spec;
  s.stack = io::readNpy(spec);
  const auto& sh = s.stack.shape;
  if (!(sh.size() == 3 || (sh.size() == 4 && sh[3] == 2)))
    throw Error(spec, "a replay .npy is (T, H, W) density or (T, H, W, 2) velocity (`vislab smoke --every K`)");
  s.stacked = true;
  for (size_t k = 0; k < sh[0]; ++k) s.steps.push_back(static_cast<long>(k));
  return s;
}

// One frame's grid from a stack: (H, W) plane k (component c of 2, or the only one).
field::ScalarGrid plane(const io::NpyArray& a, size_t k, int c, int components) {
  const int h = static_cast<int>(a.shape[1]), w = static_cast<int>(a.shape[2]);
  field::ScalarGrid g(w, h);
  const size_t at = k * static_cast<size_t>(w) * h * components;
  for (size_t i = 0; i < g.data.size(); ++i) g.data[i] = a.data[at + i * components + c];
  return g;
}
}  // namespace

FieldSeries openFieldSeries(const std::string& spec) {
  if (io::detail::extensionOf(spec) == ".npy" && spec.find_first_of("%*?") == std::string::npos &&
      fs::is_regular_file(spec))
    return stackSeries(spec);
  std::string pattern = spec;
  if (fs::is_directory(spec)) {
    const bool velocity = !io::openSeries((fs::path(spec) / "velocity_*.npy").string()).frames.empty();
    pattern = (fs::path(spec) / (velocity ? "velocity_%06d.npy" : "density_%06d.npy")).string();
  }
  const io::VolumeSeries v = io::openSeries(pattern);
  FieldSeries s;
  s.source = spec;
  for (const auto& f : v.frames) {
    s.steps.push_back(static_cast<long>(f.time));
    const std::string name = fs::path(f.path).filename().string();
    const bool isDensity = name.rfind("density_", 0) == 0;
    s.velocity.push_back(isDensity ? twin(f.path, "density_", "velocity_") : f.path);
    s.density.push_back(isDensity ? f.path : twin(f.path, "velocity_", "density_"));
  }
  return s;
}

void loadFieldFrame(const FieldSeries& s, size_t k, smoke::SmokeSolver& solver) {
  field::ScalarGrid rho, vx, vy;
  if (s.stacked) {
    const bool velocity = s.stack.shape.size() == 4;
    if (velocity)
      vx = plane(s.stack, k, 0, 2), vy = plane(s.stack, k, 1, 2);
    else
      rho = plane(s.stack, k, 0, 1);
  } else {
    if (!s.density[k].empty()) {
      io::NpyArray a = io::readNpy(s.density[k]);
      if (a.shape.size() != 2) throw Error(s.density[k], "a density frame is (H, W)");
      a.shape.insert(a.shape.begin(), 1);
      rho = plane(a, 0, 0, 1);
    }
    if (!s.velocity[k].empty()) {
      io::NpyArray a = io::readNpy(s.velocity[k]);
      if (a.shape.size() != 3 || a.shape[2] != 2) throw Error(s.velocity[k], "a velocity frame is (H, W, 2)");
      a.shape.insert(a.shape.begin(), 1);
      vx = plane(a, 0, 0, 2), vy = plane(a, 0, 1, 2);
    }
  }
  const field::ScalarGrid& any = rho.data.empty() ? vx : rho;
  if (rho.data.empty()) rho = field::ScalarGrid(any.width, any.height);
  if (vx.data.empty()) vx = vy = field::ScalarGrid(any.width, any.height);
  solver.load(rho, vx, vy, s.steps[k]);
}

}  // namespace vislab::app
