// Walks every row of the settings tables: sessions, clamping, the render key, the command-line arguments.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <set>

#include "../field_values.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
#include "settings/shadertoy_fields.h"
#include "settings/state.h"
#include "settings/view_fields.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"

using namespace vislab;
using nlohmann::json;

namespace {
// Walks one table whose rows live in the session object at `path` (e.g. {"heightplot", "camera"}): a value
// for every row survives the round trip, and a value beyond each numeric row's range is clamped with a warning
// that names the key.
template <typename Table, typename Member>
void walkTable(const Table& table, Member member, const std::vector<std::string>& path) {
  std::string where;
  for (const auto& p : path) where += p + ".";
  for (const auto& f : table) {
    const std::string name = f.name;
    CAPTURE(name);
    app::AppState a;
    auto& s = member(a);
    fields::Value other = test::otherValue(f, s);
    if (name == "dim") other.v[0] = 128;  // a grid size sanitizeDim keeps
    f.set(s, other);
    app::AppState b;
    std::vector<std::string> warnings;
    app::sessionFromJson(app::sessionToJson(a), "mem", b, warnings);
    CHECK(warnings.empty());
    CHECK(f.get(member(b)) == f.get(s));
    if (f.kind == fields::Kind::Bool || f.kind == fields::Kind::Enum) continue;
    const app::AppState defaults;
    json j = json::parse(app::sessionToJson(defaults));
    json* o = &j;
    for (const auto& p : path) o = &(*o)[p];
    json& e = f.index < 0 ? (*o)[f.key] : (*o)[f.key][f.index];
    const double above = f.max + std::max(1.0, std::abs(f.max));
    if (e.is_array())
      for (auto& x : e) x = above;
    else
      e = above;
    app::AppState c;
    warnings.clear();
    app::sessionFromJson(j.dump(), "mem", c, warnings);
    REQUIRE(warnings.size() == 1);
    const std::string key = where + f.key + (f.index >= 0 ? "[" + std::to_string(f.index) + "]" : "");
    CHECK(warnings[0].find("'" + key + "'") != std::string::npos);
    CHECK(warnings[0].find("clamped") != std::string::npos);
    const fields::Value v = f.get(member(c));
    if (name != "dim")  // sanitizeDim then makes the grid size one the solver takes
      for (int i = 0; i < v.n; ++i) CHECK(v.v[i] == doctest::Approx(f.max));
  }
}
}  // namespace

TEST_CASE("fields: every row has a unique name, a session key, a label, help and a sane range") {
  std::set<std::string> names, flags;
  auto check = [&](const auto& table) {
    for (const auto& f : table) {
      CAPTURE(f.name);
      CHECK(names.insert(f.name).second);
      if (f.cli) CHECK(flags.insert(f.cli).second);
      CHECK(std::string(f.key).size() > 0);
      CHECK(std::string(f.label).size() > 0);
      CHECK(std::string(f.help).size() > 10);
      CHECK(f.min <= f.max);
      CHECK((f.kind != fields::Kind::Enum || f.names != nullptr));
    }
  };
  check(render::renderFields());
  check(app::raycasterFields());
  // Every RenderSettings member is in the table: 41 members, material split into its four terms.
  CHECK(render::renderFields().size() == 44);
}

TEST_CASE("fields: every row survives a session round trip") {
  app::AppState a;
  auto setAll = [](const auto& table, auto& s) {
    for (const auto& f : table) f.set(s, test::otherValue(f, s));
  };
  // One value per row, all at once (each row keeps its own member, so they cannot mask each other).
  setAll(render::renderFields(), a.a().raycaster.render);
  setAll(app::raycasterFields(), a.a().raycaster);
  app::AppState b;
  std::vector<std::string> warnings;
  app::sessionFromJson(app::sessionToJson(a), "mem", b, warnings);
  for (const auto& w : warnings) MESSAGE(w);
  CHECK(warnings.empty());
  for (const auto& f : render::renderFields()) {
    CAPTURE(f.name);
    CHECK(f.get(b.a().raycaster.render) == f.get(a.a().raycaster.render));
    CHECK(!(f.get(b.a().raycaster.render) == f.get(app::AppState{}.a().raycaster.render)));
  }
  for (const auto& f : app::raycasterFields()) {
    CAPTURE(f.name);
    CHECK(f.get(b.a().raycaster) == f.get(a.a().raycaster));
  }
}

TEST_CASE("fields: every render and Raycaster row round-trips, and out of range is clamped with a warning") {
  walkTable(render::renderFields(), [](app::AppState & s) -> auto& { return s.a().raycaster.render; }, {"raycaster"});
  walkTable(app::raycasterFields(), [](app::AppState & s) -> auto& { return s.a().raycaster; }, {"raycaster"});
}

TEST_CASE("fields: a value of the wrong type is refused with a warning and the old value kept") {
  json j = json::parse(app::sessionToJson(app::AppState{}));
  j["raycaster"]["mode"] = "xray";
  j["raycaster"]["gooch"][4] = "thick";
  j["raycaster"]["cropMin"] = {0.1, 0.2};
  app::AppState s;
  std::vector<std::string> warnings;
  app::sessionFromJson(j.dump(), "mem", s, warnings);
  REQUIRE(warnings.size() == 3);
  CHECK(warnings[0].find("'raycaster.mode'") != std::string::npos);
  CHECK(warnings[0].find("\"xray\" is not slicer, mip") != std::string::npos);
  CHECK(s.a().raycaster.render.mode == render::Mode::Composite);
  CHECK(warnings[1].find("'raycaster.gooch[4]'") != std::string::npos);
  CHECK(warnings[2].find("'raycaster.cropMin'") != std::string::npos);
  CHECK(s.a().raycaster.render.cropMin == glm::vec3(0.0f));
}

TEST_CASE("fields: every picture setting changes the render key, and no other does") {
  const app::RaycasterSettings base;
  const size_t k0 = app::renderSettingsKey(base);
  for (const auto& f : render::renderFields()) {
    CAPTURE(f.name);
    app::RaycasterSettings s = base;
    f.set(s.render, test::otherValue(f, s.render));
    CHECK((app::renderSettingsKey(s) != k0) == f.has(fields::kImage));
  }
  for (const auto& f : app::raycasterFields()) {
    CAPTURE(f.name);
    app::RaycasterSettings s = base;
    f.set(s, test::otherValue(f, s));
    CHECK((app::renderSettingsKey(s) != k0) == f.has(fields::kImage));
  }
}

TEST_CASE("fields: the command-line arguments name every changed row and read back to the same value") {
  for (const auto& f : render::renderFields()) {
    if (!f.cli) continue;
    CAPTURE(f.name);
    render::RenderSettings s;
    f.set(s, test::otherValue(f, s));
    const auto args = render::renderArguments(s);
    REQUIRE(!args.empty());
    CHECK(args[0] == f.cli);
    if (f.kind == fields::Kind::Bool) {
      CHECK(args.size() == 1);
      continue;
    }
    REQUIRE(args.size() == 2);
    fields::Value v;
    std::string why;
    REQUIRE(fields::parseValue(f, args[1], v, why));
    CHECK(v == f.get(s));
  }
}

TEST_CASE("fields: parseValue refuses malformed text with a reason") {
  const auto& step = render::renderField("step");
  const auto& crop = render::renderField("cropMin");
  const auto& mode = render::renderField("mode");
  const auto& samples = render::renderField("aoSamples");
  fields::Value v;
  std::string why;
  CHECK(fields::parseValue(step, "0.5", v, why));
  CHECK(v.v[0] == 0.5);
  CHECK(!fields::parseValue(step, "0.5x", v, why));
  CHECK(why == "expected a number");
  CHECK(fields::parseValue(crop, "0.1,0.2,0.3", v, why));
  CHECK(v.v[2] == doctest::Approx(0.3));
  CHECK(!fields::parseValue(crop, "0.1,0.2", v, why));
  CHECK(why == "expected 3 numbers separated by commas");
  CHECK(!fields::parseValue(mode, "xray", v, why));
  CHECK(why == "choose slicer, mip, average, iso, composite, tf2d or mida");
  CHECK(!fields::parseValue(samples, "2.5", v, why));
  CHECK_THROWS_AS(render::renderField("noSuchField"), Error);
}

TEST_CASE("fields: the packets run only where every non-packet row keeps its default") {
  render::RenderSettings s;
  CHECK(render::packetsAllowSettings(s));
  for (const auto& f : render::renderFields()) {
    CAPTURE(f.name);
    render::RenderSettings t;
    f.set(t, test::otherValue(f, t));
    CHECK(render::packetsAllowSettings(t) == f.has(fields::kPacketSafe));
  }
  // The extensions' terms the packets do not implement, by hand: boundary, silhouette, depth cue, AO.
  for (const char* name : {"boundaryK", "silhouetteK", "depthCueK", "aoStrength"})
    CHECK(!render::renderField(name).has(fields::kPacketSafe));
}

TEST_CASE("fields: the same-picture command states the camera, the changed rows and the TF files") {
  app::RaycasterSettings rs = app::AppState{}.a().raycaster;
  rs.volume = "/data/my head.nii.gz";
  rs.render.mode = render::Mode::Iso;
  rs.render.isoValue = 0.5f;  // the core's default, but the command's is the middle of the range
  rs.render.goochEdge = 0.25f;
  const std::string cmd = app::renderCommand(rs, 320, 200);
  CHECK(cmd.rfind("vislab render '/data/my head.nii.gz' --size 320x200 --azimuth 30 --elevation 20", 0) == 0);
  CHECK(cmd.find("--mode iso") != std::string::npos);
  CHECK(cmd.find("--iso 0.5") != std::string::npos);
  CHECK(cmd.find("--jitter") != std::string::npos);  // on in the lab, off on the command line
  CHECK(cmd.find("--gooch-edge 0.25") != std::string::npos);
  CHECK(cmd.find("--step") == std::string::npos);  // unchanged rows are left out
  CHECK(cmd.find(" --out out.png") == cmd.size() - 14);
  // The TFs travel in the line as their JSON, never as a file that may not exist.
  rs.render.mode = render::Mode::Composite;
  rs.tfPoints = {{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 0.5f, 0.25f, 1}}};
  rs.tfPath = "tf.json";
  const std::string withTf = app::renderCommand(rs, 320, 200);
  CHECK(withTf.find("--tf '{\"points\":[[0.0,0.0,0.0,0.0,0.0],[1.0,1.0,0.5,0.25,1.0]]}'") != std::string::npos);
  CHECK(withTf.find("tf.json") == std::string::npos);
  rs.render.mode = render::Mode::Tf2d;
  CHECK(app::renderCommand(rs, 320, 200).find("--tf2d '{\"widgets\":[{") != std::string::npos);
}

TEST_CASE("fields: every row of the 2D, simulation and compare tables round-trips and clamps with a warning") {
  walkTable(app::simulationFields(), [](app::AppState & s) -> auto& { return s.simulation; }, {"simulation"});
  walkTable(app::smokeParamsFields(), [](app::AppState & s) -> auto& { return s.simulation.params; }, {"simulation"});
  walkTable(app::preprocessingFields(), [](app::AppState & s) -> auto& { return s.a().preprocessing; },
            {"preprocessing"});
  walkTable(app::colormapFields(), [](app::AppState & s) -> auto& { return s.a().colormap; }, {"colormap"});
  walkTable(app::colorMappingFields(), [](app::AppState & s) -> auto& { return s.a().colormap.mapping; }, {"colormap"});
  walkTable(app::heightplotFields(), [](app::AppState & s) -> auto& { return s.a().heightplot; }, {"heightplot"});
  walkTable(app::orbitCameraFields(), [](app::AppState & s) -> auto& { return s.a().heightplot.camera; },
            {"heightplot", "camera"});
  walkTable(app::isolineFields(), [](app::AppState & s) -> auto& { return s.a().isolines; }, {"isolines"});
  walkTable(app::vectorFields(), [](app::AppState & s) -> auto& { return s.a().vectors; }, {"vectors"});
  walkTable(app::compareFields(), [](app::AppState & s) -> auto& { return s.compare; }, {"compare"});
  walkTable(app::timelineFields(), [](app::AppState & s) -> auto& { return s.timeline; }, {"timeline"});
  walkTable(app::animationFields(), [](app::AppState & s) -> auto& { return s.animation; }, {"animation"});
  // A track's rows live in the tracks' array: each once in a session's second track.
  for (const auto& f : app::animationTrackFields()) {
    CAPTURE(f.name);
    app::AppState a;
    a.animation.tracks.resize(2);
    for (auto& tr : a.animation.tracks) tr.key = "raycaster.zoom", tr.keys = {{0.0, "1.0"}};
    f.set(a.animation.tracks[1], test::otherValue(f, a.animation.tracks[1]));
    app::AppState b;
    std::vector<std::string> warnings;
    app::sessionFromJson(app::sessionToJson(a), "mem", b, warnings);
    CHECK(warnings.empty());
    REQUIRE(b.animation.tracks.size() == 2);
    CHECK(f.get(b.animation.tracks[1]) == f.get(a.animation.tracks[1]));
    CHECK(!(f.get(b.animation.tracks[0]) == f.get(a.animation.tracks[1])));  // its neighbour kept the default
  }
}

TEST_CASE("fields: the view choice and the ShaderToy tables round-trip, and a pass's or channel's row too") {
  walkTable(app::appFields(), [](app::AppState & s) -> auto& { return s; }, {});
  walkTable(app::shadertoyFields(), [](app::AppState & s) -> auto& { return s.a().shadertoy; }, {"shadertoy"});
  // The pass and channel rows live in arrays of objects: each row once in Buffer C's channel 3 and in Cube A.
  for (const auto& f : app::channelFields()) {
    CAPTURE(f.name);
    app::AppState a;
    auto& c = a.a().shadertoy.buffers[2].channels[3];
    f.set(c, test::otherValue(f, c));
    app::AppState b;
    std::vector<std::string> warnings;
    app::sessionFromJson(app::sessionToJson(a), "mem", b, warnings);
    CHECK(warnings.empty());
    CHECK(f.get(b.a().shadertoy.buffers[2].channels[3]) == f.get(c));
    CHECK(!(f.get(b.a().shadertoy.buffers[2].channels[2]) == f.get(c)));  // its neighbour kept the default
  }
  for (const auto& f : app::passFields()) {
    app::AppState a;
    f.set(a.a().shadertoy.cubeA, test::otherValue(f, a.a().shadertoy.cubeA));
    app::AppState b;
    std::vector<std::string> warnings;
    app::sessionFromJson(app::sessionToJson(a), "mem", b, warnings);
    CHECK(f.get(b.a().shadertoy.cubeA) == f.get(a.a().shadertoy.cubeA));
  }
  // The session's spelling of the two-valued rows: "wrap": "repeat", "backend": "gpu".
  app::AppState a;
  a.a().shadertoy.channels[1].repeat = true;
  a.a().raycaster.gpu = true;
  const json j = json::parse(app::sessionToJson(a));
  CHECK(j["shadertoy"]["channels"][1]["wrap"] == "repeat");
  CHECK(j["shadertoy"]["channels"][0]["wrap"] == "clamp");
  CHECK(j["raycaster"]["backend"] == "gpu");
}
