#pragma once
// Private to core/src/glsl: which lines of a GLSL file the preprocessor would keep, as far as the text alone tells
// (#if / #ifdef / #ifndef / #elif / #else / #endif over the #defines seen so far), so that the include expansion
// opens no file in a group the compiler drops.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vislab::glsl::detail {

// A truth value that the text may not decide: names the driver defines (GL_*, __*), expressions over macros whose
// value is not a number, names defined inside undecided groups.
enum class Truth { False, True, Unknown };

class ConditionalGroups {
 public:
  // Reads one line: a directive changes the groups or the macros (in a live group); returns false where the line is
  // not a directive of the conditional groups or #define / #undef.
  bool read(const std::string& line);
  // Whether the current line is compiled: False inside a group known to be dropped.
  Truth live() const;

 private:
  struct Group {
    Truth branch;  // the current branch is taken
    Truth taken;   // some earlier branch was taken
  };
  Truth evaluate(const std::string& expression) const;
  std::vector<Group> groups_;
  // Macros by name: their value where it is an integer literal, nullopt otherwise; a name defined in an undecided
  // group is listed in unknown_.
  std::map<std::string, std::optional<long long>> macros_;
  std::map<std::string, bool> unknown_;
  friend class Expression;
};

}  // namespace vislab::glsl::detail
