#pragma once
// Command-line options derived from a settings table (vislab/util/fields.h): one option per row with a flag,
// its help stating the range and the default; the values are checked against the row's range when applied.
#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <span>
#include <string>

#include "vislab/util/error.h"
#include "vislab/util/fields.h"

namespace vislab::cli {

// What the user typed for each row's flag (by the row's name), filled in by CLI11.
struct FieldArguments {
  std::map<std::string, std::string> text;  // options with a value
  std::map<std::string, bool> switches;     // bool rows
};

// Registers an option for every row of `table` with a flag; `defaults` gives the help's default values.
template <typename S>
void addFieldOptions(CLI::App* sub, std::span<const fields::Field<S>> table, const S& defaults, FieldArguments& args) {
  for (const auto& f : table) {
    if (!f.cli) continue;
    if (f.kind == fields::Kind::Bool) {  // the help says what the switch does: a --no- switch turns the row off
      const bool off = std::string(f.cli).rfind("--no-", 0) == 0;
      sub->add_flag(f.cli, args.switches[f.name],
                    std::string(off ? "Turns off " : "Turns on ") + f.label + " (" + (off ? "on" : "off") +
                        " by default): " + f.help);
      continue;
    }
    // A row whose help states its own command-line default (fields::kCliOwnDefault) does not get the table's beside it.
    const std::string help =
        std::string(f.help) + " (" + fields::rangeText(f) +
        (f.has(fields::kCliOwnDefault) ? "" : "; default " + fields::formatValue(f, f.get(defaults))) + ")";
    sub->add_option(f.cli, args.text[f.name], help)->type_name(f.kind == fields::Kind::Enum ? "NAME" : "VALUE");
  }
}

// Sets every row the command line gave into s; throws vislab::Error("--flag VALUE", why) on a malformed or
// out-of-range value.
template <typename S>
void applyFieldOptions(const CLI::App* sub, std::span<const fields::Field<S>> table, const FieldArguments& args, S& s) {
  for (const auto& f : table) {
    if (!f.cli || sub->count(f.cli) == 0) continue;
    if (f.kind == fields::Kind::Bool) {
      fields::Value v = f.get(s);
      v.v[0] = std::string(f.cli).rfind("--no-", 0) == 0 ? 0.0 : 1.0;  // a switch to the non-default
      f.set(s, v);
      continue;
    }
    const std::string& text = args.text.at(f.name);
    fields::Value v;
    std::string why;
    if (!fields::parseValue(f, text, v, why)) throw Error(std::string(f.cli) + " " + text, why);
    bool changed = false;
    fields::clampValue(f, v, changed);
    if (changed) throw Error(std::string(f.cli) + " " + text, "must be in " + fields::rangeText(f));
    f.set(s, v);
  }
}

}  // namespace vislab::cli
