#pragma once
// Settings declared once: a table of Field<S> rows next to a settings struct S (as Inviwo's properties or
// f3d's options.json). Sessions, the command line, panels, render keys and the A/B list are derived from it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/util/error.h"

namespace vislab::fields {

// The names of an enum's values in the enum's order: what sessions and the command line write, and the
// labels panels show. One table per enum.
struct EnumNames {
  std::span<const char* const> names;   // "composite"
  std::span<const char* const> labels;  // "composite (1D TF)"; empty: the names
  // The value's name, "" when out of range.
  const char* name(int i) const { return i >= 0 && i < count() ? names[i] : ""; }
  // The index of a name, -1 when unknown.
  int find(std::string_view s) const {
    for (int i = 0; i < count(); ++i)
      if (s == names[i]) return i;
    return -1;
  }
  // "slicer, mip or average": for error messages.
  std::string choices() const {
    std::string out;
    for (int i = 0; i < count(); ++i) out += (i ? (i + 1 == count() ? " or " : ", ") : "") + std::string(names[i]);
    return out;
  }
  int count() const { return static_cast<int>(names.size()); }
};

// A table with one row per value of an enum, in its order, whose last value is kLast: row i's `member` is value i.
// For static_asserts beside such tables (colormaps, render modes).
template <auto kLast, auto kMember, typename Row, size_t N>
constexpr bool rowsInEnumOrder(const Row (&rows)[N]) {
  if (N != static_cast<size_t>(kLast) + 1) return false;
  for (size_t i = 0; i < N; ++i)
    if (static_cast<size_t>(rows[i].*kMember) != i) return false;
  return true;
}

// What a field holds.
enum class Kind { Bool, Int, Float, Enum, Vec3, Vec4 };

// A field's value in transit: up to four numbers (bools and enums as 0/1 and their index).
struct Value {
  std::array<double, 4> v{};
  int n = 1;
  bool operator==(const Value& o) const = default;
};

// What a field does and who reads it.
enum Flag : unsigned {
  kImage = 1u,           // changes the picture (part of the render key)
  kGpu = 2u,             // the GPU ray caster reads it (a uniform or a define)
  kPacketSafe = 4u,      // the CPU ray packets render any value of it as castRay does (they read it, or the modes
                         // they serve ignore it); a field without it must keep its default for the packets to run
  kLogarithmic = 8u,     // panels: a logarithmic slider (ranges from 0 spanning decades, e.g. viscosity)
  kCliOwnDefault = 16u,  // the command line's default is not the table's (its help states it: the iso value)
};

// One setting of a struct S.
template <typename S>
struct Field {
  const char* name;   // the member's name, "goochEdge"
  const char* key;    // session key, "gooch"
  int index;          // element of an array-valued session key; -1: the key holds the whole value
  const char* cli;    // command-line flag, "--gooch-edge"; nullptr: none. Bools: a switch to the non-default
  const char* label;  // panel label
  const char* help;   // tooltip and --help text
  Kind kind;
  double min, max;  // the valid range of every component (enums: their indices)
  unsigned flags;
  const EnumNames* names;  // Kind::Enum
  Value (*get)(const S&);
  void (*set)(S&, const Value&);
  bool has(Flag f) const { return (flags & f) != 0; }
};

namespace detail {
template <typename T>
struct MemberOf;
template <typename S, typename T>
struct MemberOf<T S::*> {
  using Struct = S;
  using Type = T;
};
// A colour struct with r, g, b members (color::Rgb), held as a Vec3.
template <typename T>
concept RgbLike = requires(T t) {
  t.r;
  t.g;
  t.b;
};
template <typename T>
constexpr Kind kindOf() {
  if constexpr (RgbLike<T>)
    return Kind::Vec3;
  else if constexpr (std::is_same_v<T, bool>)
    return Kind::Bool;
  else if constexpr (std::is_enum_v<T>)
    return Kind::Enum;
  else if constexpr (std::is_integral_v<T>)
    return Kind::Int;
  else if constexpr (std::is_floating_point_v<T>)
    return Kind::Float;
  else if constexpr (std::is_same_v<T, glm::vec3>)
    return Kind::Vec3;
  else
    return Kind::Vec4;
}
template <typename T>
Value toValue(const T& x) {
  Value out;
  if constexpr (RgbLike<T>) {
    out.n = 3;
    out.v = {x.r, x.g, x.b, 0.0};
  } else if constexpr (std::is_same_v<T, glm::vec3> || std::is_same_v<T, glm::vec4>) {
    out.n = T::length();
    for (int i = 0; i < out.n; ++i) out.v[i] = x[i];
  } else {
    out.v[0] = static_cast<double>(x);
  }
  return out;
}
template <typename T>
void fromValue(const Value& in, T& x) {
  if constexpr (RgbLike<T>) {
    x.r = static_cast<float>(in.v[0]), x.g = static_cast<float>(in.v[1]), x.b = static_cast<float>(in.v[2]);
  } else if constexpr (std::is_same_v<T, glm::vec3> || std::is_same_v<T, glm::vec4>) {
    for (int i = 0; i < T::length() && i < in.n; ++i) x[i] = static_cast<float>(in.v[i]);
  } else if constexpr (std::is_same_v<T, bool>) {
    x = in.v[0] != 0.0;
  } else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>) {
    x = static_cast<T>(static_cast<int>(std::lround(in.v[0])));
  } else {
    x = static_cast<T>(in.v[0]);
  }
}
// Member M, or its component C (C >= 0: one float of a vector member).
template <auto M, int C>
Value get(const typename MemberOf<decltype(M)>::Struct& s) {
  if constexpr (C < 0)
    return toValue(s.*M);
  else
    return toValue((s.*M)[C]);
}
template <auto M, int C>
void set(typename MemberOf<decltype(M)>::Struct& s, const Value& v) {
  if constexpr (C < 0)
    fromValue(v, s.*M);
  else
    fromValue(v, (s.*M)[C]);
}
}  // namespace detail

// The text a row reads in a table: where it is stored, what the user sees, and its valid range.
struct Text {
  const char* name;
  const char* key;  // nullptr: the member's name
  int index;
  const char* cli;
  const char* label;
  const char* help;
};

// A table row for member M of S (or its component C): field<&S::step>({...}, 0.01, 16, kImage).
template <auto M, int C = -1>
Field<typename detail::MemberOf<decltype(M)>::Struct> field(const Text& t, double lo, double hi, unsigned flags,
                                                            const EnumNames* names = nullptr) {
  using T = typename detail::MemberOf<decltype(M)>::Type;
  // An int with names (a combo's index) is an enum too, and so is a bool with two names ("cpu", "gpu").
  const bool namedInt = names && std::is_integral_v<T>;
  const Kind kind = C >= 0 ? Kind::Float : namedInt ? Kind::Enum : detail::kindOf<T>();
  if (kind == Kind::Enum && names) hi = names->count() - 1;
  if (kind == Kind::Bool) lo = 0, hi = 1;
  return {t.name,
          t.key ? t.key : t.name,  // the session key defaults to the member's name
          t.index,
          t.cli,
          t.label,
          t.help,
          kind,
          lo,
          hi,
          flags,
          names,
          &detail::get<M, C>,
          &detail::set<M, C>};
}

// Components of a kind's value.
inline int components(Kind k) {
  return k == Kind::Vec3 ? 3 : k == Kind::Vec4 ? 4 : 1;
}

// v clamped into the field's range (and whole numbers for Int, Bool, Enum); `changed` tells whether it moved.
template <typename S>
Value clampValue(const Field<S>& f, Value v, bool& changed) {
  changed = false;
  for (int i = 0; i < v.n; ++i) {
    double x = std::isfinite(v.v[i]) ? v.v[i] : f.min;  // NaN and Inf are out of every range
    if (f.kind == Kind::Int || f.kind == Kind::Enum || f.kind == Kind::Bool) x = std::round(x);
    x = std::clamp(x, f.min, f.max);
    if (x != v.v[i]) changed = true;
    v.v[i] = x;
  }
  return v;
}

// The value as the command line and the A/B list write it: "composite", "true", "0.5", "1,0,0".
template <typename S>
std::string formatValue(const Field<S>& f, const Value& v) {
  if (f.kind == Kind::Enum) return f.names ? f.names->name(static_cast<int>(v.v[0])) : "?";
  if (f.kind == Kind::Bool) return v.v[0] != 0.0 ? "true" : "false";
  std::string out;
  char buf[32];
  for (int i = 0; i < v.n; ++i) {
    if (f.kind == Kind::Int) {
      std::snprintf(buf, sizeof buf, "%.0f", v.v[i]);
    } else {
      // The shortest text that reads back to the same float: "0.8", not "0.800000012".
      const float x = static_cast<float>(v.v[i]);
      for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(x));
        if (std::strtof(buf, nullptr) == x) break;
      }
    }
    if (i) out += ',';
    out += buf;
  }
  return out;
}

// Reads the text form of formatValue; false with `why` on a malformed value (the range is not checked).
template <typename S>
bool parseValue(const Field<S>& f, const std::string& text, Value& out, std::string& why) {
  out = Value{};
  out.n = components(f.kind);
  if (f.kind == Kind::Enum) {
    const int i = f.names ? f.names->find(text) : -1;
    if (i < 0) {
      why = "choose " + (f.names ? f.names->choices() : std::string("?"));
      return false;
    }
    out.v[0] = i;
    return true;
  }
  if (f.kind == Kind::Bool) {
    if (text != "true" && text != "false" && text != "1" && text != "0") {
      why = "expected true or false";
      return false;
    }
    out.v[0] = text == "true" || text == "1";
    return true;
  }
  size_t pos = 0;
  for (int i = 0; i < out.n; ++i) {
    if (i > 0) {
      if (pos >= text.size() || text[pos] != ',') break;
      ++pos;
    }
    char* end = nullptr;
    const char* begin = text.c_str() + pos;
    out.v[i] = std::strtod(begin, &end);
    if (end == begin) break;
    if (f.kind != Kind::Int) out.v[i] = static_cast<float>(out.v[i]);  // the members are floats
    pos = static_cast<size_t>(end - text.c_str());
    if (i + 1 == out.n && pos == text.size()) {
      if (f.kind == Kind::Int && out.v[0] != std::round(out.v[0])) break;
      return true;
    }
  }
  why = out.n == 1 ? (f.kind == Kind::Int ? "expected a whole number" : "expected a number")
                   : "expected " + std::to_string(out.n) + " numbers separated by commas";
  return false;
}

// "[0, 1]", "1..256" or the choices: the valid range as help and errors state it.
template <typename S>
std::string rangeText(const Field<S>& f) {
  if (f.kind == Kind::Enum) return f.names ? f.names->choices() : "";
  if (f.kind == Kind::Bool) return "a switch";
  char buf[64];
  if (f.kind == Kind::Int)
    std::snprintf(buf, sizeof buf, "%.0f..%.0f", f.min, f.max);
  else
    std::snprintf(buf, sizeof buf, "[%g, %g]", f.min, f.max);
  return buf;
}

// The row named `name`, nullptr when the table has none.
template <typename S>
const Field<S>* find(std::span<const Field<S>> table, std::string_view name) {
  for (const auto& f : table)
    if (name == f.name) return &f;
  return nullptr;
}
// The row named `name`, which the caller knows is there (a panel, a test): vislab::Error when it is not.
template <typename S>
const Field<S>& row(std::span<const Field<S>> table, std::string_view name) {
  if (const Field<S>* f = find(table, name)) return *f;
  throw Error("setting '" + std::string(name) + "'", "no such row in its table");
}

// Appends the command-line arguments ("--step", "0.5"; a bool's switch alone) of every row with a flag whose
// value in s differs from its value in `base` (the command's defaults), in table order.
template <typename S>
void appendArguments(std::span<const Field<S>> table, const S& s, const S& base, std::vector<std::string>& out) {
  for (const auto& f : table) {
    if (!f.cli) continue;
    const Value v = f.get(s);
    if (v == f.get(base)) continue;
    out.push_back(f.cli);
    if (f.kind != Kind::Bool) out.push_back(formatValue(f, v));
  }
}

}  // namespace vislab::fields
