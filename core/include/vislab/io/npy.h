#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "vislab/field/grid2d.h"

namespace vislab::io {

// An n-dimensional array read from .npy, converted to float32, C order (last index fastest).
struct NpyArray {
  std::vector<size_t> shape;  // e.g. (rows, cols) or (Z, Y, X)
  std::vector<float> data;    // product(shape) values
  std::string dtype;          // the file's descr, e.g. "<f4"
};

// Parses a .npy image in memory (format versions 1-3; dtypes f4 f8 i1 u1 i2 u2 i4 u4, little-endian,
// C order). Throws vislab::Error("<name>", why) for anything else or for sizes that do not add up.
NpyArray parseNpy(const std::vector<uint8_t>& bytes, const std::string& name);
// Reads a .npy file.
NpyArray readNpy(const std::string& path);
// Writes float32 data of the given shape as .npy version 1.0 (through a temporary file and rename).
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data);

// A 2D array (rows = y, cols = x) as a grid; throws if the array is not 2D.
field::ScalarGrid gridFromNpy(const NpyArray& a, const std::string& name);
// Writes a grid as a (height, width) float32 array.
void writeGridNpy(const std::string& path, const field::ScalarGrid& g);

// Whole file as bytes; throws vislab::Error(path, strerror) when it cannot be read.
std::vector<uint8_t> readFileBytes(const std::string& path);
// Writes bytes to path + ".tmp" and renames it over path, so a crash never leaves half a file.
void writeFileAtomic(const std::string& path, const void* data, size_t size);

}  // namespace vislab::io
