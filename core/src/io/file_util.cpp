#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io {

namespace {
// The rest of a stream that has no size (a pipe, a FIFO, a process substitution such as --tf <(echo ...)).
std::vector<uint8_t> readStream(std::FILE* f, const std::string& path) {
  std::vector<uint8_t> bytes;
  uint8_t buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.insert(bytes.end(), buf, buf + n);
  const bool failed = std::ferror(f) != 0;
  if (failed) throw Error(path, "read failed");
  return bytes;
}

// Whether writing `path` must go to it directly: standard output ("-"), a device or FIFO, or a symbolic link (renaming
// over it would replace the link, or a device such as /dev/stdout, with a regular file).
bool writeDirectly(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || !fs::exists(link)) return false;
  return fs::is_symlink(link) || !fs::is_regular_file(fs::status(path, ec));
}
}  // namespace

std::vector<uint8_t> readFileBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(path, ec)) {  // a stream: read to its end
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw Error(path, std::strerror(errno));
    try {
      auto bytes = readStream(f, path);
      std::fclose(f);
      return bytes;
    } catch (...) {
      std::fclose(f);
      throw;
    }
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path, std::strerror(errno));
  f.seekg(0, std::ios::end);
  const std::streamoff n = f.tellg();
  if (n < 0) throw Error(path, "cannot determine the file size");
  f.seekg(0);
  std::vector<uint8_t> bytes(static_cast<size_t>(n));
  if (n > 0 && !f.read(reinterpret_cast<char*>(bytes.data()), n)) throw Error(path, "read failed");
  return bytes;
}

void writeFileAtomic(const std::string& path, const void* data, size_t size) {
  if (path == "-" || writeDirectly(path)) {
    std::FILE* f = path == "-" ? stdout : std::fopen(path.c_str(), "wb");
    if (!f) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
    const bool ok = std::fwrite(data, 1, size, f) == size;
    const bool closed = f == stdout ? std::fflush(f) == 0 : std::fclose(f) == 0;
    if (!ok || !closed) throw Error(path, std::string("write failed: ") + std::strerror(errno));
    return;
  }
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  const bool ok = std::fwrite(data, 1, size, f) == size;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error(path, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path, "cannot rename the temporary file: " + ec.message());
  }
}

}  // namespace vislab::io
