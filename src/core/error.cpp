#include "planemesh/error.hpp"

namespace planemesh {

namespace {

std::string join_details(const std::string& summary, const std::vector<std::string>& details) {
  std::string text = summary;
  for (const auto& line : details) {
    text += '\n';
    text += line;
  }
  return text;
}

}  // namespace

Error::Error(ErrorCode code, const std::string& summary, std::vector<std::string> details)
    : std::runtime_error(join_details(summary, details)),
      code_(code),
      details_(std::move(details)) {}

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kParse:
      return "parse error";
    case ErrorCode::kInvalidInput:
      return "invalid input";
    case ErrorCode::kInvalidDomain:
      return "invalid domain";
    case ErrorCode::kDegenerate:
      return "degenerate input";
    case ErrorCode::kLimitReached:
      return "limit reached";
    case ErrorCode::kResourceLimit:
      return "resource limit";
    case ErrorCode::kIo:
      return "i/o error";
    case ErrorCode::kInternal:
      return "internal error";
  }
  return "error";
}

}  // namespace planemesh
