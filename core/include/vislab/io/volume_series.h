#pragma once
// Volumes in time: what a series names (a 4D NIfTI, a numbered file pattern, a glob, ParaView's .pvd collection,
// VTK's .series JSON) as a list of frames, each a file (and the volume within it) at a data time, read one frame at
// a time. A single 3D volume is a series of one frame at time 0.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "vislab/io/volume_io.h"
#include "vislab/volume/histogram.h"

namespace vislab::io {

struct SeriesFrame {
  std::string path;   // the file
  int volume = -1;    // the volume within it (a 4D NIfTI's t index); -1: the file holds one
  double time = 0.0;  // data time, in the series' unit
};

struct VolumeSeries {
  std::string source;               // what was opened: "run/rho_%04d.vti", "run.pvd", ...
  std::vector<SeriesFrame> frames;  // in time order
  std::string timeUnit;  // "s", "ms", "us" (a NIfTI's xyzt_units), or "" (the files' numbers or the collection's)
  size_t size() const { return frames.size(); }
};

// True when spec names a series by its shape alone: a printf number (%d, %04d) or a glob (*, ?) in the file name,
// or a .pvd or .series file. (A 4D NIfTI is a series too, found by openSeries from its header.)
bool namesSeries(const std::string& spec);

// The frames spec names: a pattern's files sorted by their number (the number is the time), a glob's in natural
// order (time = index), a collection's by their time steps (files relative to the collection's folder), a 4D NIfTI's
// volumes at toffset + k pixdim[4]. Every file must exist. Errors: vislab::Error("<spec>", "<why>").
VolumeSeries openSeries(const std::string& spec);

// Frame k, read as readVolume reads its file. first: the series' first frame, whose shape and geometry every frame
// must have (an error naming the file otherwise); null: not checked.
volume::Volume readFrame(const VolumeSeries& s, size_t k, LoadProgress* progress = nullptr,
                         const ReadOptions& options = {}, const volume::Volume* first = nullptr);

// The frame shown at data time t: the last whose time is <= t (the first before it).
size_t frameAtTime(const VolumeSeries& s, double t);

// The file name of frame number k of a printf pattern ("rho_%04d.vti", 7 -> "rho_0007.vti"); an error where the file
// name holds no single %d (or %0Nd).
std::string patternFile(const std::string& pattern, int k);

// ParaView's collection at `pvd`: one <DataSet timestep part="0" file> per frame, files relative to the .pvd's folder
// where they lie below it (written atomically).
void writeCollection(const std::string& pvd, const std::vector<SeriesFrame>& frames);

// The values over every frame: their range (the least minimum and the largest maximum) and histogram (bins equal bins
// over that range; a frame is counted in 4096 bins over its own range and re-binned, so a count lands within 1/4096
// of its frame's range of its value's bin). Each frame read in turn (one held at a time); progress: the fraction of
// frames read, and its cancel flag (vislab::Error "cancelled").
struct SeriesValues {
  float lo = 0.0f, hi = 0.0f;
  volume::Histogram1D histogram;
};
SeriesValues seriesValues(const VolumeSeries& s, LoadProgress* progress = nullptr, const ReadOptions& options = {},
                          int bins = 256);

// Every frame of s in one 4D NIfTI-1 (.nii, or .nii.gz gzipped): float32 voxels, the first frame's shape and
// geometry (every frame is held to them), dim[4] = the frame count, toffset the first time and pixdim[4] the step
// (seconds in xyzt_units; a series whose times have no unit is written with its numbers as seconds). NIfTI holds one
// step: uneven times are written with their mean step and a warning. The image is built in memory (the frames as
// float32, refused beyond the memory left) and written atomically.
void writeNiftiSeries(const std::string& path, const VolumeSeries& s, const ReadOptions& options,
                      std::vector<std::string>& warnings);

}  // namespace vislab::io
