#include "report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace planemesh::cli {

void Reporter::info(const std::string& line) const {
  if (level_ != Level::kQuiet) std::fprintf(stderr, "%s\n", line.c_str());
}

void Reporter::detail(const std::string& line) const {
  if (level_ == Level::kVerbose) std::fprintf(stderr, "%s\n", line.c_str());
}

void Reporter::warning(const std::string& message) const {
  if (level_ != Level::kQuiet) std::fprintf(stderr, "warning: %s\n", message.c_str());
}

void Reporter::diagnostics(const Diagnostics& diagnostics, std::size_t limit) const {
  std::size_t shown = 0;
  for (const auto& d : diagnostics) {
    if (shown == limit) {
      warning("... and " + std::to_string(diagnostics.size() - limit) + " more like these");
      return;
    }
    if (d.level == Diagnostic::Level::kWarning) {
      warning(d.message);
    } else {
      info(d.message);
    }
    ++shown;
  }
}

ProgressBar::ProgressBar(bool wanted) : enabled_(wanted && isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(const StageProgress& progress) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (progress.stage != stage_) {
    clear();
    stage_ = progress.stage;
    stage_start_ = now;
  }
  if (now - stage_start_ < kDelay || (drawn_ && now - last_draw_ < kRedraw)) return;
  last_draw_ = now;
  constexpr int kWidth = 24;
  char line[160];
  const double seconds = std::chrono::duration<double>(now - stage_start_).count();
  if (progress.total > 0) {
    const double fraction =
        std::min(0.99, static_cast<double>(progress.done) / static_cast<double>(progress.total));
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(kWidth - filled), '-');
    std::snprintf(line, sizeof line, "  %-12s [%s] %3d%%  %zu of ~%zu %s", stage_.c_str(),
                  bar.c_str(), static_cast<int>(fraction * 100), progress.done, progress.total,
                  std::string(progress.unit).c_str());
  } else {
    std::snprintf(line, sizeof line, "  %-12s %zu %s", stage_.c_str(), progress.done,
                  std::string(progress.unit).c_str());
  }
  std::string text = line;
  if (progress.passes > 0)
    text += ", pass " + std::to_string(progress.pass) + "/" + std::to_string(progress.passes);
  char clock[32];
  std::snprintf(clock, sizeof clock, "  %.0f s", seconds);
  text += clock;
  // \r returns to the line's start, ESC [K erases what a longer previous bar left.
  std::fprintf(stderr, "\r%s\x1b[K", text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::clear() {
  if (!drawn_) return;
  std::fputs("\r\x1b[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

void print_error(const std::string& message) {
  // Multi-line errors (every violation of a domain) keep the prefix on each line.
  std::size_t start = 0;
  while (start <= message.size()) {
    const std::size_t end = message.find('\n', start);
    const std::string line =
        message.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::fprintf(stderr, "error: %s\n", line.c_str());
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

}  // namespace planemesh::cli
