// Errors and diagnostics. The library never prints and never exits: a failure is an Error
// exception carrying a code and a message that names the offending items (ids, coordinates,
// file positions); non-fatal conditions are Diagnostics returned with a stage's result.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace planemesh {

enum class ErrorCode {
  kParse,          // an input file could not be read: missing, unreadable or malformed (then
                   // the message gives file, line and column)
  kInvalidInput,   // input values out of range (NaN, non-positive weight, bad option value)
  kInvalidDomain,  // the domain breaks the rules of a planar domain (crossing edges, ...)
  kDegenerate,     // input without a 2-D answer (all points collinear, fewer than 3 points)
  kLimitReached,   // a built-in node or iteration limit was reached
  kResourceLimit,  // a limit the caller set (time, node count) or the machine's memory
  kIo,             // a file could not be opened or written
  kInternal,       // an invariant failed: a bug, never expected on any input
};

[[nodiscard]] const char* to_string(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  // An error that gathers several findings (e.g. every violation of a domain at once); what()
  // holds the summary followed by one finding per line.
  Error(ErrorCode code, const std::string& summary, std::vector<std::string> details);

  [[nodiscard]] ErrorCode code() const { return code_; }
  [[nodiscard]] const std::vector<std::string>& details() const { return details_; }

 private:
  ErrorCode code_;
  std::vector<std::string> details_;
};

struct Diagnostic {
  enum class Level { kWarning, kNote };
  Level level = Level::kWarning;
  std::string message;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace planemesh
