// What the CLI says on stderr: "error: ..." and "warning: ..." lines, and progress lines that
// --quiet silences and --verbose extends. stdout is kept for data.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/monitor.hpp"

namespace planemesh::cli {

class Reporter {
 public:
  enum class Level { kQuiet, kNormal, kVerbose };
  explicit Reporter(bool quiet) : level_(quiet ? Level::kQuiet : Level::kNormal) {}
  explicit Reporter(Level level) : level_(level) {}
  void info(const std::string& line) const;
  void detail(const std::string& line) const;  // --verbose only
  void warning(const std::string& message) const;
  // At most `limit` lines, then one line that counts the rest.
  void diagnostics(const Diagnostics& diagnostics, std::size_t limit = 10) const;
  [[nodiscard]] bool verbose() const { return level_ == Level::kVerbose; }
  [[nodiscard]] bool quiet() const { return level_ == Level::kQuiet; }

 private:
  Level level_;
};

// One line on stderr redrawn in place while a long stage runs: only when stderr is a terminal,
// and only once the stage has run for kDelay, so that quick runs print plain lines alone.
class ProgressBar {
 public:
  explicit ProgressBar(bool wanted);
  void update(const StageProgress& progress);
  // Erases the bar, before any other line is printed.
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kDelay{1000};
  static constexpr std::chrono::milliseconds kRedraw{100};

  bool enabled_;
  bool drawn_ = false;
  std::string stage_;
  Clock::time_point stage_start_{};
  Clock::time_point last_draw_{};
};

void print_error(const std::string& message);

}  // namespace planemesh::cli
