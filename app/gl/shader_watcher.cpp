#include "gl/shader_watcher.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace vislab::gl {

long long ShaderWatcher::stampOf(const Program& p, const std::string& file) const {
  std::error_code ec;
  const auto path = std::filesystem::path(p.shaderRoot()) / file;
  const auto t = std::filesystem::last_write_time(path, ec);
  if (ec) return -1;  // missing right now (an editor mid-save): a change when it comes back
  const auto size = std::filesystem::file_size(path, ec);
  // Mixed in unsigned arithmetic: wrapping is defined there (a signed overflow would be UB).
  const auto mixed = static_cast<unsigned long long>(t.time_since_epoch().count()) * 31u + (ec ? 0u : size);
  return static_cast<long long>(mixed & 0x7fffffffffffffffull);
}

void ShaderWatcher::restamp(Watched& w) {
  w.stamps.clear();
  for (const auto& st : w.program->stages()) w.stamps[st.path] = stampOf(*w.program, st.path);
  for (const auto& f : w.program->files()) w.stamps[f] = stampOf(*w.program, f);
}

void ShaderWatcher::report(const Program& p, bool ok, double now) {
  ShaderLogEntry e{now, p.name(), ok, ok ? "rebuilt" : p.error()};
  if (!ok)
    std::cerr << "error: shader " << p.name() << ":\n"
              << p.error() << (p.valid() ? "(keeping the previous program)\n" : "");
  log_.push_back(std::move(e));
  if (log_.size() > 200) log_.erase(log_.begin(), log_.begin() + 100);
}

void ShaderWatcher::note(const std::string& source, const std::string& message, double now) {
  std::cerr << "note: " << source << ": " << message << "\n";
  log_.push_back({now, source, false, message});
  if (log_.size() > 200) log_.erase(log_.begin(), log_.begin() + 100);
}

void ShaderWatcher::watch(Program* p, double now) {
  const bool ok = p->rebuild();
  if (!ok) report(*p, ok, now);
  Watched w{p, {}, p->contentHash(), ok};
  restamp(w);
  watched_.push_back(std::move(w));
}

void ShaderWatcher::unwatch(Program* p) {
  watched_.erase(std::remove_if(watched_.begin(), watched_.end(), [p](const Watched& w) { return w.program == p; }),
                 watched_.end());
}

int ShaderWatcher::poll(double now) {
  if (now - last_ < interval_) return 0;
  last_ = now;
  int rebuilt = 0;
  for (auto& w : watched_) {
    bool changed = false;
    for (const auto& [file, stamp] : w.stamps)
      if (stampOf(*w.program, file) != stamp) changed = true;
    if (!changed) continue;
    restamp(w);
    // Content check: an editor touching a file without changing it (or saving twice) is no rebuild.
    const size_t h = w.program->assembleHash();
    if (h == w.hash) continue;
    const bool ok = w.program->rebuild();
    w.hash = w.program->contentHash();
    w.lastOk = ok;
    restamp(w);
    report(*w.program, ok, now);
    ++rebuilt;
  }
  return rebuilt;
}

void ShaderWatcher::rebuildAll(double now) {
  for (auto& w : watched_) {
    w.lastOk = w.program->rebuild();
    w.hash = w.program->contentHash();
    restamp(w);
    report(*w.program, w.lastOk, now);
  }
}

std::vector<const Program*> ShaderWatcher::failing() const {
  std::vector<const Program*> out;
  for (const auto& w : watched_)
    if (!w.lastOk) out.push_back(w.program);
  return out;
}

}  // namespace vislab::gl
