// vislab animate: a session's keyframes into numbered pictures and a movie; each frame equals the still of its
// interpolated session (--print-session K), runs repeat exactly, a series plays by itself, bad input is refused.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "binary.h"
#include "video/video_writer.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"

using namespace vislab::test;
namespace io = vislab::io;

namespace {
std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}
void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}
// The largest difference of two PNGs' channels, in 1/255.
int maxDifference(const std::string& a, const std::string& b) {
  const std::string ta = readAll(a), tb = readAll(b);
  const auto pa = io::decodePng(std::vector<uint8_t>(ta.begin(), ta.end()), a);
  const auto pb = io::decodePng(std::vector<uint8_t>(tb.begin(), tb.end()), b);
  REQUIRE(pa.rgba.size() == pb.rgba.size());
  int worst = 0;
  for (size_t i = 0; i < pa.rgba.size(); ++i) worst = std::max(worst, std::abs(pa.rgba[i] - pb.rgba[i]));
  return worst;
}
}  // namespace

TEST_CASE("animate: a camera turn into frames, each the still of its session, the same every run; a movie") {
  const std::string dir = tmp("animate");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  writeText(dir + "/turn.json", R"({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:32"},
    "animation": {"tracks": [{"key": "raycaster.azimuth", "keys": [{"t": 0, "value": 0}, {"t": 1, "value": 360}]}]}})");
  const std::string common = "animate --session " + dir + "/turn.json --fps 4 --size 64x64";
  auto r = runVislab(common + " --out " + dir + "/a/");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("animate: 4 frames (1.00 s at 4 fps, 64x64)") != std::string::npos);
  for (int k = 0; k < 4; ++k) CHECK(std::filesystem::exists(dir + "/a/frame_000" + std::to_string(k) + ".png"));
  CHECK(!std::filesystem::exists(dir + "/a/frame_0004.png"));  // t = 1 is the next turn's frame 0
  // Frame 2 is at t = 0.5: azimuth 180 in its session, and `render --session` of that session draws it.
  r = runVislab(common + " --print-session 2");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["raycaster"]["azimuth"].get<double>() == doctest::Approx(180.0));
  CHECK(!j.contains("animation"));
  writeText(dir + "/f2.json", r.output);
  r = runVislab("render --session " + dir + "/f2.json --size 64x64 --out " + dir + "/still2.png");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(maxDifference(dir + "/still2.png", dir + "/a/frame_0002.png") <= 1);
  CHECK(maxDifference(dir + "/a/frame_0000.png", dir + "/a/frame_0001.png") > 10);  // the camera moved
  // Deterministic: a second run writes the same bytes.
  REQUIRE(runVislab(common + " --out " + dir + "/b/").code == 0);
  for (int k = 0; k < 4; ++k) {
    const std::string name = "/frame_000" + std::to_string(k) + ".png";
    CHECK(readAll(dir + "/a" + name) == readAll(dir + "/b" + name));
  }
  r = runVislab(common + " --out " + dir + "/turn.mp4");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto info = vislab::video::probeVideo(dir + "/turn.mp4");
  CHECK(info.frames == 4);
  CHECK(info.width == 64);
  CHECK(info.codec == "h264");
}

TEST_CASE("animate: a series plays by itself over the duration, each frame an equal share") {
  const std::string dir = tmp("animate_series");
  std::filesystem::create_directories(dir);
  for (int k : {1, 2, 3}) {
    std::vector<float> d(4 * 4 * 4, static_cast<float>(k));
    io::writeNpy(dir + "/f_" + std::to_string(k) + ".npy", {4, 4, 4}, d.data());
  }
  writeText(dir + "/s.json", R"({"view": "volume", "raycaster": {"volume": ")" + dir + R"(/f_%d.npy"}})");
  for (auto [k, frame] : {std::pair{0, 0}, {1, 0}, {2, 1}, {5, 2}}) {  // 6 frames of 3 s: two per series frame
    const auto r =
        runVislab("animate --session " + dir + "/s.json --duration 3 --fps 2 --print-session " + std::to_string(k));
    REQUIRE_MESSAGE(r.code == 0, r.output);
    CHECK(nlohmann::json::parse(r.output)["raycaster"]["frame"] == frame);
  }
  // Without --duration the Timeline's rate decides: 3 frames at its default 10 a second.
  const auto r = runVislab("animate --session " + dir + "/s.json --fps 10 --size 32x32 --out " + dir + "/out/");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("3 frames (0.30 s at 10 fps") != std::string::npos);
}

TEST_CASE("animate: keys of unknown settings or out of range, nothing to animate, bad options") {
  const std::string dir = tmp("animate_bad");
  std::filesystem::create_directories(dir);
  writeText(dir + "/bad.json", R"({"animation": {"tracks": [{"key": "raycaster.stepp", "keys": [{"t": 0, "value": 1}]},
    {"key": "raycaster.step", "keys": [{"t": 1, "value": 99}]}]}})");
  auto r = runVislab("animate --session " + dir + "/bad.json --out " + dir + "/x/");
  CHECK(r.code == 1);
  CHECK(r.output.find("error: " + dir + "/bad.json: animation track 'raycaster.stepp': no such session key") !=
        std::string::npos);
  CHECK(r.output.find("'raycaster.step' at 1 s: session key 'raycaster.step': 99 is outside [0.01, 16]") !=
        std::string::npos);
  CHECK(!std::filesystem::exists(dir + "/x"));
  writeText(dir + "/still.json", R"({"raycaster": {"volume": "builtin:ct-phantom:16"}})");
  r = runVislab("animate --session " + dir + "/still.json --out " + dir + "/x/");
  CHECK(r.code == 1);
  CHECK(r.output.rfind("error: " + dir + "/still.json: nothing moves", 0) == 0);
  r = runVislab("animate --session " + dir + "/still.json --duration 0.2 --fps 5 --size 16x16 --out " + dir + "/m.avi");
  CHECK(r.output.rfind("error: --out " + dir + "/m.avi: write a movie .mp4 or .webm, or a folder/", 0) == 0);
  r = runVislab("animate --session " + dir + "/still.json --duration 0.2 --fps 5 --print-session 1");
  CHECK(r.code == 1);
  CHECK(r.output.rfind("error: --print-session: the movie has frames 0..0", 0) == 0);
  CHECK(runVislab("animate --session " + dir + "/missing.json --out x/").code == 1);
}
