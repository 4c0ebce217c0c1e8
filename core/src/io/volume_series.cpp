#include "vislab/io/volume_series.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"

namespace vislab::io {

namespace {
namespace fs = std::filesystem;

std::string numberText(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The frames in time order (equal times keep their listed order).
void sortByTime(VolumeSeries& s) {
  std::stable_sort(s.frames.begin(), s.frames.end(),
                   [](const SeriesFrame& a, const SeriesFrame& b) { return a.time < b.time; });
}

// a before b with runs of digits compared as numbers ("f2" < "f10"), as file managers sort.
bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i1 = i, j1 = j;
      while (i1 < a.size() && std::isdigit(static_cast<unsigned char>(a[i1]))) ++i1;
      while (j1 < b.size() && std::isdigit(static_cast<unsigned char>(b[j1]))) ++j1;
      const std::string x = a.substr(i, i1 - i), y = b.substr(j, j1 - j);
      const size_t zx = x.find_first_not_of('0'), zy = y.find_first_not_of('0');
      const std::string nx = zx == std::string::npos ? "" : x.substr(zx),
                        ny = zy == std::string::npos ? "" : y.substr(zy);
      if (nx.size() != ny.size()) return nx.size() < ny.size();
      if (nx != ny) return nx < ny;
      i = i1, j = j1;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

// The regular files in dir whose names `match` accepts, in natural order.
template <typename Match>
std::vector<std::string> filesIn(const std::string& spec, const fs::path& dir, Match match) {
  std::error_code ec;
  if (!fs::is_directory(dir.empty() ? "." : dir, ec)) throw Error(spec, "no folder " + dir.string());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.empty() ? "." : dir, ec))
    if (e.is_regular_file(ec) && match(e.path().filename().string())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end(), naturalLess);
  if (names.empty()) throw Error(spec, "no file matches");
  return names;
}

// "rho_%04d.vti": the files whose name is the pattern with a number, sorted by it; the number is the frame's time.
VolumeSeries numbered(const std::string& spec) {
  const fs::path p(spec);
  const std::string name = p.filename().string();
  static const std::regex number("%(0?)([0-9]*)d");
  std::smatch m;
  if (!std::regex_search(name, m, number)) throw Error(spec, "expected one %d (or %04d) in the file name");
  const std::string before = name.substr(0, m.position(0)), after = name.substr(m.position(0) + m.length(0));
  VolumeSeries s;
  s.source = spec;
  std::vector<std::pair<long, std::string>> hits;
  const auto names = filesIn(spec, p.parent_path(), [&](const std::string& n) {
    if (n.size() <= before.size() + after.size() || n.compare(0, before.size(), before) != 0 ||
        n.compare(n.size() - after.size(), after.size(), after) != 0)
      return false;
    const std::string digits = n.substr(before.size(), n.size() - before.size() - after.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return false;
    char back[64];
    std::snprintf(back, sizeof back, ("%" + m[1].str() + m[2].str() + "d").c_str(), std::stoi(digits));
    return digits == back;  // %04d takes 0007, not 7 or 00007
  });
  for (const auto& n : names)
    s.frames.push_back(
        {(p.parent_path() / n).string(), -1,
         static_cast<double>(std::stol(n.substr(before.size(), n.size() - before.size() - after.size())))});
  sortByTime(s);
  return s;
}

// "run/*.vti": the files the glob matches in natural order, at times 0, 1, 2, ...
VolumeSeries globbed(const std::string& spec) {
  const fs::path p(spec);
  const std::string pattern = p.filename().string();
  if (p.parent_path().string().find_first_of("*?[") != std::string::npos)
    throw Error(spec, "a glob in the folder's name: only the file name may hold * or ?");
  VolumeSeries s;
  s.source = spec;
  const auto names =
      filesIn(spec, p.parent_path(), [&](const std::string& n) { return fnmatch(pattern.c_str(), n.c_str(), 0) == 0; });
  for (size_t i = 0; i < names.size(); ++i)
    s.frames.push_back({(p.parent_path() / names[i]).string(), -1, static_cast<double>(i)});
  return s;
}

// ParaView's collection: <DataSet timestep="0.5" part="0" file="a.vti"/> per time step (files relative to the .pvd).
VolumeSeries collection(const std::string& spec) {
  const std::string text = readText(spec);
  if (text.find("Collection") == std::string::npos) throw Error(spec, "not a VTK Collection (no <Collection>)");
  static const std::regex attribute("([A-Za-z_]+)\\s*=\\s*\"([^\"]*)\"");
  VolumeSeries s;
  s.source = spec;
  const fs::path dir = fs::path(spec).parent_path();
  for (size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
    const size_t end = text.find('>', at);
    if (end == std::string::npos) throw Error(spec, "an unfinished <DataSet> element");
    const std::string tag = text.substr(at, end - at);
    std::string file, part = "0";
    double time = static_cast<double>(s.frames.size());
    for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attribute); it != std::sregex_iterator(); ++it) {
      const std::string key = (*it)[1], value = (*it)[2];
      if (key == "file") file = value;
      if (key == "part") part = value;
      if (key == "timestep") {
        char* stop = nullptr;
        time = std::strtod(value.c_str(), &stop);
        if (stop == value.c_str() || !std::isfinite(time)) throw Error(spec, "timestep \"" + value + "\" is no number");
      }
    }
    if (file.empty()) throw Error(spec, "a <DataSet> without a file");
    if (part != "0")
      throw Error(spec, "time step " + numberText(time) + " has several parts (part=\"" + part +
                            "\"): write one file per time step (a .pvti holds the pieces)");
    s.frames.push_back({fs::path(file).is_absolute() ? file : (dir / file).string(), -1, time});
  }
  if (s.frames.empty()) throw Error(spec, "the collection names no data set");
  sortByTime(s);
  return s;
}

// VTK's file series: {"file-series-version": "1.0", "files": [{"name": "a.vti", "time": 0}, ...]}.
VolumeSeries jsonSeries(const std::string& spec) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readText(spec));
  } catch (const nlohmann::json::exception& e) {
    throw Error(spec, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("files") || !j["files"].is_array())
    throw Error(spec, "expected {\"files\": [{\"name\": ..., \"time\": ...}, ...]}");
  VolumeSeries s;
  s.source = spec;
  const fs::path dir = fs::path(spec).parent_path();
  for (const auto& f : j["files"]) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string())
      throw Error(spec, "file " + std::to_string(s.frames.size()) + " has no \"name\"");
    const double time =
        f.contains("time") && f["time"].is_number() ? f["time"].get<double>() : static_cast<double>(s.frames.size());
    const std::string name = f["name"].get<std::string>();
    s.frames.push_back({fs::path(name).is_absolute() ? name : (dir / name).string(), -1, time});
  }
  if (s.frames.empty()) throw Error(spec, "the series names no file");
  sortByTime(s);
  return s;
}

// A NIfTI or NRRD file: its volumes when it has several, else the one.
VolumeSeries fileSeries(const std::string& spec, const formats::SeriesTimes& t) {
  VolumeSeries s;
  s.source = spec;
  s.timeUnit = t.count > 1 ? t.unit : "";
  if (t.count <= 1) s.frames.push_back({spec, -1, 0.0});
  for (int k = 0; k < t.count && t.count > 1; ++k)
    s.frames.push_back({spec, k, t.times.size() == size_t(t.count) ? t.times[size_t(k)] : t.offset + k * t.step});
  return s;
}

std::string shapeText(const volume::Volume& v) {
  return std::to_string(v.dims.x) + " x " + std::to_string(v.dims.y) + " x " + std::to_string(v.dims.z);
}
bool sameGeometry(const volume::Geometry& a, const volume::Geometry& b) {
  auto near = [](glm::dvec3 x, glm::dvec3 y) {
    return glm::all(glm::lessThanEqual(glm::abs(x - y), glm::dvec3(1e-6)));
  };
  for (int k = 0; k < 3; ++k)
    if (!near(a.direction[k], b.direction[k])) return false;
  return near(a.spacing, b.spacing) && near(a.origin, b.origin);
}

// A DICOM folder or file (its folder's series): what readVolume reads as DICOM.
bool isDicom(const std::string& spec, const std::string& ext) {
  std::error_code ec;
  if (spec.rfind("builtin:", 0) == 0) return false;
  return fs::is_directory(spec, ec) || ext == ".dcm" || (fs::is_regular_file(spec, ec) && formats::isDicomFile(spec));
}
}  // namespace

bool namesSeries(const std::string& spec) {
  if (spec.rfind("builtin:", 0) == 0) return false;
  const std::string name = fs::path(spec).filename().string();
  const std::string ext = detail::extensionOf(spec);
  return name.find('%') != std::string::npos || name.find_first_of("*?") != std::string::npos || ext == ".pvd" ||
         ext == ".series";
}

VolumeSeries openSeries(const std::string& spec) {
  const std::string name = fs::path(spec).filename().string(), ext = detail::extensionOf(spec);
  VolumeSeries s;
  if (name.find('%') != std::string::npos)
    s = numbered(spec);
  else if (name.find_first_of("*?") != std::string::npos)
    s = globbed(spec);
  else if (ext == ".pvd")
    s = collection(spec);
  else if (ext == ".series")
    s = jsonSeries(spec);
  else if ((ext == ".nii" || ext == ".nii.gz") && fs::is_regular_file(spec))
    s = fileSeries(spec, formats::niftiTimes(spec));
  else if ((ext == ".nrrd" || ext == ".nhdr") && fs::is_regular_file(spec))
    s = fileSeries(spec, formats::nrrdTimes(formats::MappedFile(spec).view(), spec));
  else if (isDicom(spec, ext))
    s = fileSeries(spec, formats::dicomTimes(spec, ""));
  else
    s = {spec, {{spec, -1, 0.0}}, ""};  // one volume (readVolume says what is wrong with it)
  std::error_code ec;
  for (size_t k = 0; k < s.frames.size() && s.frames.size() > 1; ++k)
    if (!fs::exists(s.frames[k].path, ec))
      throw Error(spec, "frame " + std::to_string(k) + ": " + s.frames[k].path + ": no such file");
  return s;
}

volume::Volume readFrame(const VolumeSeries& s, size_t k, LoadProgress* progress, const ReadOptions& options,
                         const volume::Volume* first) {
  if (k >= s.frames.size())
    throw Error(s.source, "no frame " + std::to_string(k) + ": the series has " + std::to_string(s.frames.size()));
  const SeriesFrame& f = s.frames[k];
  ReadOptions o = options;
  if (f.volume >= 0) o.frame = f.volume;
  volume::Volume v = readVolume(f.path, progress, o);
  if (first && v.dims != first->dims)
    throw Error(f.path, "frame " + std::to_string(k) + " is " + shapeText(v) + ", the series' first " +
                            shapeText(*first) + ": every frame needs the first one's shape");
  if (first && !sameGeometry(v.geometry, first->geometry))
    throw Error(f.path, "frame " + std::to_string(k) +
                            " has another spacing, origin or direction than the first: every frame needs its geometry");
  return v;
}

size_t frameAtTime(const VolumeSeries& s, double t) {
  size_t k = 0;
  while (k + 1 < s.frames.size() && s.frames[k + 1].time <= t) ++k;
  return k;
}

std::string patternFile(const std::string& pattern, int k) {
  const fs::path p(pattern);
  const std::string name = p.filename().string();
  static const std::regex number("%(0?[0-9]*)d");
  std::smatch m;
  if (!std::regex_search(name, m, number) || name.find('%', m.position(0) + 1) != std::string::npos)
    throw Error(pattern, "expected one %d (or %04d) in the file name");
  char digits[32];
  std::snprintf(digits, sizeof digits, ("%" + m[1].str() + "d").c_str(), k);
  return (p.parent_path() / (name.substr(0, m.position(0)) + digits + name.substr(m.position(0) + m.length(0))))
      .string();
}

void writeCollection(const std::string& pvd, const std::vector<SeriesFrame>& frames) {
  const fs::path dir = fs::absolute(fs::path(pvd)).parent_path();
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "  <Collection>\n";
  for (const auto& f : frames) {
    const fs::path file = fs::absolute(f.path);
    const fs::path rel = file.lexically_relative(dir);
    const bool below = !rel.empty() && rel.native().rfind("..", 0) != 0;
    x << "    <DataSet timestep=\"" << f.time << "\" group=\"\" part=\"0\" file=\""
      << (below ? rel.string() : file.string()) << "\"/>\n";
  }
  x << "  </Collection>\n</VTKFile>\n";
  const std::string text = x.str();
  writeFileAtomic(pvd, text.data(), text.size());
}

SeriesValues seriesValues(const VolumeSeries& s, LoadProgress* progress, const ReadOptions& options, int bins) {
  SeriesValues out;
  out.lo = std::numeric_limits<float>::infinity(), out.hi = -out.lo;
  std::vector<volume::Histogram1D> fine;  // 4096 bins a frame: 32 KiB each
  volume::Volume first;
  for (size_t k = 0; k < s.size(); ++k) {
    if (progress && progress->cancel) throw Error(s.source, "cancelled");
    const volume::Volume v = readFrame(s, k, nullptr, options, k ? &first : nullptr);
    if (k == 0) first.dims = v.dims, first.geometry = v.geometry;
    out.lo = std::min(out.lo, v.minValue), out.hi = std::max(out.hi, v.maxValue);
    fine.push_back(volume::histogram1D(v, 4096));
    if (progress) progress->fraction = static_cast<float>(k + 1) / static_cast<float>(s.size());
  }
  if (s.size() == 0) out.lo = out.hi = 0.0f;
  out.histogram = {out.lo, out.hi, std::vector<double>(static_cast<size_t>(std::max(bins, 1)), 0.0)};
  for (const auto& h : fine) volume::addRebinned(h, out.histogram);
  return out;
}

void writeNiftiSeries(const std::string& path, const VolumeSeries& s, const ReadOptions& options,
                      std::vector<std::string>& warnings) {
  if (s.frames.empty()) throw Error(s.source, "the series has no frames");
  const double t0 = s.frames.front().time, n = static_cast<double>(s.size());
  const double dt = s.size() > 1 ? (s.frames.back().time - t0) / (n - 1.0) : 1.0;
  for (size_t k = 1; k < s.size(); ++k)
    if (std::abs(s.frames[k].time - (t0 + dt * static_cast<double>(k))) > 1e-6 * std::max(1.0, std::abs(dt))) {
      warnings.push_back("the frames' times are not evenly spaced; NIfTI holds one step: written with the mean, " +
                         std::to_string(dt));
      break;
    }
  if (s.timeUnit == "ms" || s.timeUnit == "us")
    warnings.push_back("times in " + s.timeUnit + " are written as seconds (NIfTI's xyzt_units of this writer)");
  volume::Volume first = readFrame(s, 0, nullptr, options);
  const uint64_t frameBytes = 4ull * first.voxelCount();
  if (frameBytes * s.size() > util::availableMemory())
    throw Error(path, "the 4D image (" + util::formatBytes(frameBytes * s.size()) +
                          ") does not fit in the memory left: write a pattern ('out/f_%04d.nii') instead");
  std::vector<uint8_t> out = formats::niftiHeader(first, static_cast<int>(s.size()), t0, dt);
  out.reserve(out.size() + frameBytes * s.size());
  for (size_t k = 0; k < s.size(); ++k) {
    volume::Volume v = k ? readFrame(s, k, nullptr, options, &first) : first;
    volume::toFloatStorage(v);
    const auto* bytes = reinterpret_cast<const uint8_t*>(v.data.data());
    out.insert(out.end(), bytes, bytes + frameBytes);  // little-endian float32, as the header says (x86 and ARM)
  }
  if (detail::extensionOf(path) == ".nii.gz") out = formats::gzip(out);
  writeFileAtomic(path, out.data(), out.size());
}

}  // namespace vislab::io
