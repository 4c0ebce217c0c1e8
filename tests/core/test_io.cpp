#include <doctest/doctest.h>

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "hand_files.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/util/error.h"

namespace io = vislab::io;
using vislab::test::handNpy;

namespace {
std::string tmpPath(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

}  // namespace

TEST_CASE("npy: round trip of a 2D float32 grid") {
  vislab::field::ScalarGrid g(3, 2);
  g.data = {1, 2, 3, 4, 5, 6.5f};
  const std::string p = tmpPath("vislab_test_rt.npy");
  io::writeGridNpy(p, g);
  const auto a = io::readNpy(p);
  REQUIRE(a.shape.size() == 2);
  CHECK(a.shape[0] == 2);
  CHECK(a.shape[1] == 3);
  CHECK(a.dtype == "<f4");
  const auto back = io::gridFromNpy(a, p);
  CHECK(back.at(2, 1) == 6.5f);
  CHECK(back.at(0, 1) == 4.0f);
  std::remove(p.c_str());
}

TEST_CASE("npy: hand-written float64 and int16 headers") {
  const double d[] = {0.5, -1.25};
  auto a = io::parseNpy(handNpy("<f8", "(2,)", d, sizeof d), "f8");
  REQUIRE(a.data.size() == 2);
  CHECK(a.data[1] == -1.25f);
  const int16_t s[] = {-300, 7, 9, 11};
  a = io::parseNpy(handNpy("<i2", "(2, 2)", s, sizeof s), "i2");
  CHECK(a.data[0] == -300.0f);
  CHECK(a.shape[1] == 2);
}

TEST_CASE("npy: bad input is an error, never a crash") {
  const float f[] = {1, 2, 3};
  CHECK_THROWS_AS(io::parseNpy(handNpy("<f4", "(4,)", f, sizeof f), "short"), vislab::Error);  // truncated
  CHECK_THROWS_AS(io::parseNpy(handNpy("<c8", "(1,)", f, 8), "complex"), vislab::Error);       // dtype
  CHECK_THROWS_AS(io::parseNpy(handNpy("<f1", "(1,)", f, 4), "no 1-byte floats"), vislab::Error);
  CHECK_THROWS_AS(io::parseNpy({1, 2, 3}, "tiny"), vislab::Error);
  CHECK_THROWS_AS(io::parseNpy(handNpy("<f4", "(99999999999, 99999999999)", f, 4), "huge"), vislab::Error);
  const auto one = io::parseNpy(handNpy("<f4", "(3,)", f, sizeof f), "1d");
  CHECK_THROWS_AS(io::gridFromNpy(one, "1d"), vislab::Error);  // a 2D field is required
  CHECK_THROWS_AS(io::readNpy("/nonexistent/file.npy"), vislab::Error);
  try {
    io::readNpy("/nonexistent/file.npy");
  } catch (const vislab::Error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/file.npy: ") == 0);
  }
}

TEST_CASE("png: encode then decode gives the same pixels") {
  std::vector<uint8_t> px(5 * 3 * 4);
  for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>(i * 7);
  const auto bytes = io::encodePng(5, 3, 4, px.data());
  CHECK(bytes[1] == 'P');
  const auto img = io::decodePng(bytes, "mem");
  CHECK(img.width == 5);
  CHECK(img.height == 3);
  CHECK(img.rgba == px);
  CHECK_THROWS_AS(io::decodePng({1, 2, 3}, "junk"), vislab::Error);
}

TEST_CASE("files that are not regular: a link is written through, never renamed over; a FIFO is read as a stream") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vislab_not_regular";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "target.csv", link = dir / "link.csv";
  io::writeFileAtomic(target.string(), "old", 3);
  fs::create_symlink(target, link);
  io::writeFileAtomic(link.string(), "new!", 4);
  CHECK(fs::is_symlink(link));  // still the link (a rename would have put a regular file in its place)
  const auto back = io::readFileBytes(target.string());
  CHECK(std::string(back.begin(), back.end()) == "new!");
  // A FIFO (what --tf <(echo ...) hands over) has no size: read to its end.
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::thread writer([&] {
    std::FILE* f = std::fopen(fifo.c_str(), "wb");
    std::fputs("streamed", f);
    std::fclose(f);
  });
  const auto streamed = io::readFileBytes(fifo.string());
  writer.join();
  CHECK(std::string(streamed.begin(), streamed.end()) == "streamed");
  fs::remove_all(dir);
}
