#include "model/session_autosave.h"

#include "vislab/io/npy.h"

namespace vislab::app {

bool SessionAutosave::update(double now, const std::function<std::string()>& text, std::string& error) {
  if (path_.empty() || now - lastLook_ < period_) return false;
  lastLook_ = now;
  std::string t = text();
  if (t == saved_) return false;
  try {
    io::writeFileAtomic(path_, t.data(), t.size());  // a kill mid-write leaves the previous file whole
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  saved_ = std::move(t);
  return true;
}

}  // namespace vislab::app
