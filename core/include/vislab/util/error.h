#pragma once
#include <stdexcept>
#include <string>

namespace vislab {

// The one error shape of the project: "<what>: <why>"; the CLI prefixes "error: " and exits non-zero.
class Error : public std::runtime_error {
 public:
  Error(const std::string& what, const std::string& why) : std::runtime_error(what + ": " + why) {}
};

}  // namespace vislab
