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
  bool inexact = false;       // some 64-bit integer did not fit float32 exactly (it was rounded)
};

// What a .npy header says: numpy's format versions 1-3, a dictionary with descr, fortran_order and shape.
struct NpyHeader {
  std::string dtype;          // descr as written, e.g. "<i2"
  char kind = 'f';            // 'f' float, 'i' signed, 'u' unsigned integer ('b' bool is read as 'u')
  size_t itemSize = 4;        // bytes per element: 1, 2, 4 or 8
  bool bigEndian = false;     // '>' (and '=' / '|' are the machine's little-endian order)
  bool fortranOrder = false;  // first index fastest (np.save of a transposed array, nibabel's get_fdata())
  std::vector<size_t> shape;
  size_t dataOffset = 0;  // where the elements begin in the file
  // The product of the shape.
  size_t count() const;
  // The numpy name of the element type: "float32", "int16", "uint64", "float16", ...
  std::string typeName() const;
};

// Parses the header of a .npy image of n bytes and checks that its elements fit in them. Dtypes: f2 f4 f8, i1 i2 i4
// i8, u1 u2 u4 u8, b1, either byte order. Throws vislab::Error("<name>", why) otherwise.
NpyHeader parseNpyHeader(const uint8_t* bytes, size_t n, const std::string& name);
// The elements of a Fortran-ordered array (first index fastest) in C order (last index fastest), itemSize bytes each.
void fortranToC(const uint8_t* src, const std::vector<size_t>& shape, size_t itemSize, uint8_t* dst);
// count elements of the header's type (C order already) as float32; returns false where some value is not exact.
bool npyToFloat(const NpyHeader& h, const uint8_t* elements, size_t count, float* dst);

// Parses a .npy image in memory into float32 in C order (Fortran-ordered arrays transposed). Throws
// vislab::Error("<name>", why) for anything parseNpyHeader refuses or for sizes that do not add up.
NpyArray parseNpy(const std::vector<uint8_t>& bytes, const std::string& name);
// Reads a .npy file.
NpyArray readNpy(const std::string& path);
// Writes float32 data of the given shape as .npy version 1.0 (through a temporary file and rename).
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data);
// The same for elements of any numpy type: descr ("<i2", "|u1", ...) and their size in bytes, little-endian data.
void writeNpyElements(const std::string& path, const std::vector<size_t>& shape, const std::string& descr,
                      const void* data, size_t itemSize);

// A 2D array (rows = y, cols = x) as a grid; throws if the array is not 2D.
field::ScalarGrid gridFromNpy(const NpyArray& a, const std::string& name);
// Writes a grid as a (height, width) float32 array.
void writeGridNpy(const std::string& path, const field::ScalarGrid& g);

// Whole file as bytes; throws vislab::Error(path, strerror) when it cannot be read.
std::vector<uint8_t> readFileBytes(const std::string& path);
// Writes bytes to path + ".tmp" and renames it over path, so a crash never leaves half a file.
void writeFileAtomic(const std::string& path, const void* data, size_t size);

}  // namespace vislab::io
