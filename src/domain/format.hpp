// Numbers, points and id lists as they appear in the domain's messages.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planemesh/geometry.hpp"

namespace planemesh::detail {

// The shortest text that reads back to the same double ("0.1", "1e+300", "nan").
std::string format_number(double value);
// "(x, y)".
std::string format_point(Point p);
// A message names this many items of a list at most: a boundary of a million edges can be wrong
// as a whole, and the violation's id vectors hold them all.
inline constexpr std::size_t kMaxListed = 20;
// "3, 5 and 8"; "0, 1, ..., 19 and 5 more" for a list longer than kMaxListed.
std::string format_list(const std::vector<std::size_t>& values);

}  // namespace planemesh::detail
