// Message formatting shared by the curve checks and the domain validation. Numbers use the
// shortest round-trip form so that a coordinate in a message can be searched for in the input.
#include "domain/format.hpp"

#include <charconv>
#include <cmath>

namespace planemesh::detail {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

std::string format_point(Point p) {
  // Appending (rather than "(" + ...) also avoids a false -Wrestrict warning of GCC 12.
  std::string text(1, '(');
  text += format_number(p.x);
  text += ", ";
  text += format_number(p.y);
  text += ')';
  return text;
}

std::string format_list(const std::vector<std::size_t>& values) {
  std::string text;
  const std::size_t listed = values.size() > kMaxListed ? kMaxListed : values.size();
  for (std::size_t i = 0; i < listed; ++i) {
    if (i > 0) text += i + 1 == values.size() ? " and " : ", ";
    text += std::to_string(values[i]);
  }
  if (listed < values.size()) text += " and " + std::to_string(values.size() - listed) + " more";
  return text;
}

}  // namespace planemesh::detail
