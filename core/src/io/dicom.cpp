// DICOM series through GDCM (Debian's libgdcm-dev): the files of a folder (or of one file's folder) grouped by
// Series Instance UID, the largest series unless one is named, its slices sorted by Image Position (Patient) along
// the slice normal (never by file name). Geometry from Image Orientation (Patient), Image Position (Patient),
// Pixel Spacing and the measured slice spacing, in DICOM's LPS, turned into RAS; values through Rescale Slope and
// Intercept; every transfer syntax GDCM decodes (compressed ones included).
#include <gdcmDirectory.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmScanner.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "formats.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"

namespace vislab::io::formats {

namespace {
const gdcm::Tag kSeries(0x0020, 0x000e), kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kRows(0x0028, 0x0010),
    kColumns(0x0028, 0x0011), kTemporal(0x0020, 0x0100), kTrigger(0x0018, 0x1060);

// "a\b\c" as numbers.
std::vector<double> numbers(const char* text) {
  std::vector<double> out;
  if (!text) return out;
  std::string s(text);
  std::replace(s.begin(), s.end(), '\\', ' ');
  std::istringstream in(s);
  for (double x; in >> x;) out.push_back(x);
  return out;
}
std::string trimmed(const char* text) {
  return text ? trim(text) : std::string();
}

struct Slice {
  std::string file;
  glm::dvec3 position;
  double depth = 0.0;              // along the slice normal
  std::optional<double> temporal;  // Temporal Position Identifier
  std::optional<double> trigger;   // Trigger Time, ms
};

std::optional<double> numberOf(const char* text) {
  const auto v = numbers(text);
  if (v.size() != 1 || !std::isfinite(v[0])) return std::nullopt;
  return v[0];
}

VoxelType dicomType(const gdcm::PixelFormat& pf, const std::string& file) {
  switch (pf.GetScalarType()) {
    case gdcm::PixelFormat::UINT8:
      return VoxelType::U8;
    case gdcm::PixelFormat::INT8:
      return VoxelType::I8;
    case gdcm::PixelFormat::UINT16:
      return VoxelType::U16;
    case gdcm::PixelFormat::INT16:
      return VoxelType::I16;
    case gdcm::PixelFormat::UINT32:
      return VoxelType::U32;
    case gdcm::PixelFormat::INT32:
      return VoxelType::I32;
    case gdcm::PixelFormat::FLOAT32:
      return VoxelType::F32;
    case gdcm::PixelFormat::FLOAT64:
      return VoxelType::F64;
    default:
      throw Error(file, std::string("unsupported DICOM pixel type ") + pf.GetScalarTypeAsString());
  }
}

// Reads one slice's voxels (after the rescale) into dst; its size must be w x h.
void readSlice(const std::string& file, int w, int h, float* dst) {
  gdcm::ImageReader reader;
  reader.SetFileName(file.c_str());
  if (!reader.Read()) throw Error(file, "GDCM cannot read this DICOM image (or decode its transfer syntax)");
  const gdcm::Image& img = reader.GetImage();
  if (static_cast<int>(img.GetColumns()) != w || static_cast<int>(img.GetRows()) != h)
    throw Error(file, "slices of different sizes in one series (" + std::to_string(img.GetColumns()) + " x " +
                          std::to_string(img.GetRows()) + " against " + std::to_string(w) + " x " + std::to_string(h) +
                          ")");
  const gdcm::PixelFormat& pf = img.GetPixelFormat();
  if (pf.GetSamplesPerPixel() != 1) throw Error(file, "colour DICOM images are not volumes (one sample per pixel)");
  std::vector<char> buf(img.GetBufferLength());
  if (!img.GetBuffer(buf.data())) throw Error(file, "GDCM cannot decode the pixel data");
  const size_t n = static_cast<size_t>(w) * h;
  const VoxelType t = dicomType(pf, file);
  if (buf.size() < n * voxelTypeSize(t)) throw Error(file, "the pixel data is shorter than the image");
  detail::decodeVoxels(reinterpret_cast<const uint8_t*>(buf.data()), n, t, false, dst, nullptr, file);
  const double slope = img.GetSlope(), intercept = img.GetIntercept();
  if (slope != 1.0 || intercept != 0.0)
    for (size_t i = 0; i < n; ++i) dst[i] = static_cast<float>(dst[i] * slope + intercept);
}

// The DICOM files of a folder (not recursing) grouped by series.
std::map<std::string, std::vector<std::string>> seriesOf(const std::string& folder, gdcm::Scanner& scanner) {
  gdcm::Directory dir;
  dir.Load(folder.c_str(), false);
  scanner.AddTag(kSeries);
  scanner.AddTag(kPosition);
  scanner.AddTag(kOrientation);
  scanner.AddTag(kRows);
  scanner.AddTag(kColumns);
  scanner.AddTag(kTemporal);
  scanner.AddTag(kTrigger);
  if (!scanner.Scan(dir.GetFilenames())) throw Error(folder, "cannot scan the folder's DICOM files");
  std::map<std::string, std::vector<std::string>> series;
  for (const auto& f : dir.GetFilenames()) {
    if (!scanner.IsKey(f.c_str())) continue;  // not DICOM
    const std::string uid = trimmed(scanner.GetValue(f.c_str(), kSeries));
    if (scanner.GetValue(f.c_str(), kPosition)) series[uid].push_back(f);
  }
  return series;
}
}  // namespace

namespace {
// The voxel type the values have: the file's where they are stored as they are, else the smallest integer type
// that holds every value of a rescale by integers (a phase map in [-4096, 4094] from uint16 is int16), else float32.
std::string valueType(const volume::Volume& v, VoxelType stored, bool rescaled, bool integralRescale) {
  if (!rescaled) return voxelTypeName(stored);
  if (!integralRescale) return "float32";
  for (VoxelType t : {VoxelType::U8, VoxelType::I8, VoxelType::U16, VoxelType::I16, VoxelType::U32, VoxelType::I32}) {
    const bool isSigned = t == VoxelType::I8 || t == VoxelType::I16 || t == VoxelType::I32;
    const double bits = 8.0 * static_cast<double>(voxelTypeSize(t));
    const double lo = isSigned ? -std::exp2(bits - 1) : 0.0,
                 hi = isSigned ? std::exp2(bits - 1) - 1 : std::exp2(bits) - 1;
    if (v.minValue >= lo && v.maxValue <= hi) return voxelTypeName(t);
  }
  return "float32";
}

// The slice spacing as measured (the median gap along the normal); uneven spacing and gaps (a missing slice) are
// reported in warnings.
double sliceSpacing(const std::vector<Slice>& slices, const std::string& path, std::vector<std::string>& warnings) {
  if (slices.size() < 2) return 1.0;
  std::vector<double> gaps;
  for (size_t i = 1; i < slices.size(); ++i) gaps.push_back(slices[i].depth - slices[i - 1].depth);
  std::sort(gaps.begin(), gaps.end());
  const double spacing = gaps[gaps.size() / 2];
  if (!(spacing > 1e-6)) throw Error(path, "two slices at the same position: not one volume");
  if (gaps.back() - gaps.front() > 1e-3 * spacing) {
    std::ostringstream w;
    w << "uneven slice spacing (" << gaps.front() << " to " << gaps.back() << "; " << spacing << " used)";
    if (gaps.back() > 1.5 * spacing) w << ": a slice may be missing";
    warnings.push_back(w.str());
  }
  return spacing;
}
}  // namespace

namespace {
// The chosen series of a folder: its slices (unsorted), their axes (rows along r, columns along c, n = r x c) and
// every series UID the folder holds.
struct ScannedSeries {
  std::vector<Slice> slices;
  glm::dvec3 r{1, 0, 0}, c{0, 1, 0}, n{0, 0, 1};
  std::vector<std::string> uids;
  std::string uid;
};

ScannedSeries scanSeries(const std::string& path, const std::string& seriesUid) {
  // GDCM's warnings (a "Forcing Modality LUT ..." per slice) would fill the user's terminal: what matters is reported
  // as this reader's errors and warnings.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool isDir = fs::is_directory(path, ec);
  const std::string folder = isDir ? path : fs::path(path).parent_path().string();
  gdcm::Scanner scanner;
  const auto series = seriesOf(folder.empty() ? "." : folder, scanner);
  if (series.empty()) throw Error(path, "no DICOM images with an Image Position (Patient) here");
  ScannedSeries out;
  // The series: named, else the one of the file given, else the largest.
  out.uid = seriesUid;
  if (out.uid.empty() && !isDir && scanner.IsKey(path.c_str()))
    out.uid = trimmed(scanner.GetValue(path.c_str(), kSeries));
  if (out.uid.empty())
    out.uid = std::max_element(series.begin(), series.end(), [](const auto& a, const auto& b) {
                return a.second.size() < b.second.size();
              })->first;
  const auto chosen = series.find(out.uid);
  if (chosen == series.end())
    throw Error(path, "no series '" + out.uid + "' here (--series UID; `vislab info` lists them)");
  for (const auto& [id, files] : series) out.uids.push_back(id);
  const auto& files = chosen->second;
  const auto iop = numbers(scanner.GetValue(files[0].c_str(), kOrientation));
  if (iop.size() != 6) throw Error(files[0], "no Image Orientation (Patient) of 6 numbers");
  // Unit cosines (files round them to a few digits), so the pixel spacing stays as written.
  out.r = glm::normalize(glm::dvec3(iop[0], iop[1], iop[2]));
  out.c = glm::normalize(glm::dvec3(iop[3], iop[4], iop[5]));
  out.n = glm::normalize(glm::cross(out.r, out.c));
  for (const auto& f : files) {
    const auto ipp = numbers(scanner.GetValue(f.c_str(), kPosition));
    if (ipp.size() != 3) throw Error(f, "no Image Position (Patient) of 3 numbers");
    Slice sl{f, {ipp[0], ipp[1], ipp[2]}};
    sl.depth = glm::dot(sl.position, out.n);
    sl.temporal = numberOf(scanner.GetValue(f.c_str(), kTemporal));
    sl.trigger = numberOf(scanner.GetValue(f.c_str(), kTrigger));
    out.slices.push_back(sl);
  }
  return out;
}

// The slices in time: one volume unless slices share a position; then one frame per Temporal Position Identifier
// (else per Trigger Time), each sorted along the normal, at the mean Trigger Time of its slices (ms; else at its
// identifier). Every frame must have the first one's slice positions.
struct TimeFrames {
  std::vector<std::vector<Slice>> frames;
  std::vector<double> times;
  std::string unit;
};

bool sharesPositions(const std::vector<Slice>& sorted) {
  for (size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].depth - sorted[i - 1].depth < 1e-4) return true;
  return false;
}

void checkFrame(const std::vector<Slice>& frame, const std::vector<Slice>& first, double key, const std::string& path) {
  bool same = frame.size() == first.size();
  for (size_t i = 0; same && i < frame.size(); ++i) same = std::abs(frame[i].depth - first[i].depth) < 1e-4;
  if (!same)
    throw Error(path, "the temporal position " + util::formatNumber(key) + " has " + std::to_string(frame.size()) +
                          " slices at other positions than the first one's " + std::to_string(first.size()) +
                          ": every frame needs the same slices");
}

TimeFrames timeFrames(std::vector<Slice> slices, const std::string& path) {
  std::stable_sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.depth < b.depth; });
  TimeFrames t;
  if (!sharesPositions(slices)) return {{slices}, {0.0}, ""};
  auto all = [&](auto has) { return std::all_of(slices.begin(), slices.end(), has); };
  const bool byTemporal = all([](const Slice& s) { return s.temporal.has_value(); });
  const bool timed = all([](const Slice& s) { return s.trigger.has_value(); });
  if (!byTemporal && !timed)
    throw Error(path,
                "slices share a position and no Temporal Position Identifier (0020,0100) or Trigger Time "
                "(0018,1060) tells them apart: not one volume");
  std::map<double, std::vector<Slice>> groups;  // in time order; each stays sorted along the normal
  for (const Slice& s : slices) groups[byTemporal ? *s.temporal : *s.trigger].push_back(s);
  for (const auto& [key, frame] : groups) {
    checkFrame(frame, groups.begin()->second, key, path);
    double sum = 0.0;
    for (const Slice& s : frame) sum += timed ? *s.trigger : key;
    t.frames.push_back(frame);
    t.times.push_back(sum / static_cast<double>(frame.size()));
  }
  t.unit = timed ? "ms" : "";
  return t;
}
}  // namespace

bool isDicomFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char b[132] = {};
  return f.read(b, 132) && std::string(b + 128, 4) == "DICM";
}

SeriesTimes dicomTimes(const std::string& path, const std::string& uid) {
  const TimeFrames t = timeFrames(scanSeries(path, uid).slices, path);
  SeriesTimes out;
  out.count = static_cast<int>(t.frames.size());
  out.unit = t.unit;
  out.times = t.times;
  return out;
}

volume::Volume readDicom(const std::string& path, const std::string& seriesUid, LoadProgress* p, int frame) {
  const ScannedSeries scanned = scanSeries(path, seriesUid);
  const TimeFrames t = timeFrames(scanned.slices, path);
  if (frame < 0 || static_cast<size_t>(frame) >= t.frames.size())
    throw Error(path, "no frame " + std::to_string(frame) + ": the series has " + std::to_string(t.frames.size()));
  const std::vector<Slice>& slices = t.frames[static_cast<size_t>(frame)];
  volume::Volume v;
  v.arrays = scanned.uids;
  v.arrayName = scanned.uid;
  v.arrayKind = "series";
  const double spacingZ = sliceSpacing(slices, path, v.warnings);
  // The first slice decides the size and the in-plane spacing.
  gdcm::ImageReader first;
  first.SetFileName(slices[0].file.c_str());
  if (!first.Read()) throw Error(slices[0].file, "GDCM cannot read this DICOM image");
  const gdcm::Image& img = first.GetImage();
  v.dims = {static_cast<int>(img.GetColumns()), static_cast<int>(img.GetRows()), static_cast<int>(slices.size())};
  const size_t perSlice = static_cast<size_t>(v.dims.x) * v.dims.y;
  detail::checkedVoxelCount(v.dims, path);
  detail::requireVoxelMemory(v.dims, 0, p, path);
  v.type = voxelTypeName(dicomType(img.GetPixelFormat(), slices[0].file));
  v.data.resize(perSlice * slices.size());
  for (size_t i = 0; i < slices.size(); ++i) {
    if (p && p->cancel) throw Error(path, "cancelled");
    readSlice(slices[i].file, v.dims.x, v.dims.y, v.data.data() + i * perSlice);
    if (p) p->fraction = static_cast<float>(i + 1) / static_cast<float>(slices.size());
  }
  volume::updateRange(v);
  const double slope = img.GetSlope(), intercept = img.GetIntercept();
  v.type = valueType(v, dicomType(img.GetPixelFormat(), slices[0].file), slope != 1.0 || intercept != 0.0,
                     slope == std::round(slope) && intercept == std::round(intercept));
  const glm::dvec3 spacing(img.GetSpacing(0), img.GetSpacing(1), spacingZ);  // GDCM: x along rows, y down columns
  v.geometry = volume::flipLpsRas(
      volume::geometryFrom(spacing, glm::dmat3(scanned.r, scanned.c, scanned.n), slices[0].position, true, path));
  return v;
}

}  // namespace vislab::io::formats
