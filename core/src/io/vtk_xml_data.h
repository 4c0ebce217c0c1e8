#pragma once
// The binary layouts of a VTK XML <DataArray> (VTK's vtkXMLWriter, as the VTK file formats document them): raw
// appended bytes or base64 text (appended with encoding="base64", or an inline format="binary" array), each either a
// byte-count header then the values, or with compressor="vtkZLibDataCompressor" a block header (number of blocks,
// block size, last block's size, each block's compressed size) then the zlib blocks. In base64 a compressed array's
// header and blocks are encoded apart (two base64 runs), an uncompressed array's count and values as one. Header words
// are header_type (UInt32, or UInt64).
#include <cstdint>
#include <string>
#include <vector>

#include "formats.h"

namespace vislab::io::formats {

struct VtkBinaryLayout {
  size_t headerBytes = 4;   // header_type: 4 (UInt32) or 8 (UInt64)
  bool bigEndian = false;   // byte_order, for the header words (the values are swapped by their reader)
  bool compressed = false;  // compressor="vtkZLibDataCompressor"
};

// The array's `expected` bytes of values, starting at src (raw: the header's first byte; base64: its first character,
// whitespace allowed). Errors name the file: vislab::Error(name, why) for a truncated, broken or mis-sized array.
std::vector<uint8_t> vtkArrayBytes(const uint8_t* src, size_t n, bool base64, const VtkBinaryLayout& layout,
                                   size_t expected, const std::string& name);

// base64 (RFC 4648) of text: `bytes` decoded bytes from the start, whitespace skipped; `used` is the characters
// read (a whole number of 4-character groups). False when the text ends first or holds another character.
bool decodeBase64(const uint8_t* text, size_t n, size_t bytes, std::vector<uint8_t>& out, size_t& used);

// The value of attribute `name` inside a tag's text, or "".
std::string xmlAttr(const std::string& tag, const std::string& name);
// The text of the first opening tag <name ...> in head (at: where it starts; npos and "" when there is none).
std::string xmlTag(const std::string& head, const std::string& name, size_t& at);

}  // namespace vislab::io::formats
