#pragma once
// The headless subcommands (docs/conventions.md#command-line), one file each. Each add* registers its options on
// the CLI11 app and sets `run` to the work it does when chosen; errors are thrown as vislab::Error.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace vislab::cli {

using Runner = std::function<void()>;

void addColormapCommand(CLI::App& app, Runner& run);
void addFilterCommand(CLI::App& app, Runner& run);
void addSmokeCommand(CLI::App& app, Runner& run);
void addIsolinesCommand(CLI::App& app, Runner& run);
void addInfoCommand(CLI::App& app, Runner& run);
void addConvertCommand(CLI::App& app, Runner& run);
void addSampleCommand(CLI::App& app, Runner& run);
void addRenderCommand(CLI::App& app, Runner& run);
void addCompareCommand(CLI::App& app, Runner& run);
void addStreamlinesCommand(CLI::App& app, Runner& run);
void addLicCommand(CLI::App& app, Runner& run);

// Parses "WxH" with each side in [minSide, maxSide]; false when malformed or out of range.
bool parseSize(const std::string& text, int& w, int& h, int minSide, int maxSide);

// Runs work once, then `repeat` more times, and prints "<name>: median X ms over N runs" (computation only).
void timedRepeat(const char* name, int repeat, const std::function<void()>& work);

}  // namespace vislab::cli
