// The session saved while the lab runs, on a clock the test moves by hand.
#include <doctest/doctest.h>

#include <filesystem>

#include "vislab/io/npy.h"

#include "model/session_autosave.h"

TEST_CASE("autosave: a change is written within the period, an unchanged session is not written again") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vislab_autosave";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "last-session.json").string();
  vislab::app::SessionAutosave a(path, 2.0);
  std::string text = "{\"v\": 1}", error;
  int made = 0;
  auto session = [&] {
    ++made;
    return text;
  };
  CHECK(a.update(0.0, session, error));  // the first look writes
  auto read = [&] {
    const auto b = vislab::io::readFileBytes(path);
    return std::string(b.begin(), b.end());
  };
  CHECK(read() == "{\"v\": 1}");
  text = "{\"v\": 2}";
  CHECK(!a.update(1.0, session, error));  // within the period: not even looked at
  CHECK(made == 1);
  CHECK(a.update(2.5, session, error));  // 2.5 s after the last look: written
  CHECK(read() == "{\"v\": 2}");
  CHECK(!a.update(5.0, session, error));  // unchanged: nothing written
  CHECK(made == 3);
  // A folder that cannot be written: an error, and the next look tries again.
  vislab::app::SessionAutosave bad((dir / "missing" / "s.json").string(), 2.0);
  CHECK(!bad.update(0.0, session, error));
  CHECK(!error.empty());
  vislab::app::SessionAutosave none("", 2.0);  // no autosave (offline runs, --session)
  CHECK(!none.update(0.0, session, error));
  fs::remove_all(dir);
}
