#include "planemesh/monitor.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "planemesh/error.hpp"

namespace planemesh {

namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", seconds);
  return text;
}

std::string what_was_done(const StageProgress& p) {
  std::string text = std::to_string(p.done);
  if (p.total > 0) text += " of about " + std::to_string(p.total);
  text += " " + std::string(p.unit) + " done";
  if (p.passes > 0)
    text += ", in pass " + std::to_string(p.pass) + " of " + std::to_string(p.passes);
  text += "; the mesh has " + std::to_string(p.nodes) + " nodes";
  return text;
}

}  // namespace

StageMonitor::StageMonitor(std::function<void(const StageProgress&)> on_progress,
                           const RunLimits& limits, Clock::time_point origin)
    : on_progress_(std::move(on_progress)),
      limits_(limits),
      origin_(limits.time_origin.value_or(origin)) {
  if (limits_.check_memory)
    memory_budget_ =
        limits_.max_memory_bytes > 0 ? limits_.max_memory_bytes : physical_memory_bytes();
}

std::string StageMonitor::memory_budget_text() const {
  return std::to_string(memory_budget_ >> 20) + " MiB " +
         (limits_.max_memory_bytes > 0 ? "memory limit" : "of physical memory");
}

// Two measures, because either can run ahead: the nodes made so far times the peak a node costs
// by the end of the run (the output mesh and the renumbering come later), and what the process
// already holds.
void StageMonitor::check_memory(const StageProgress& progress) const {
  if (memory_budget_ == 0) return;
  const std::size_t projected = progress.nodes * SizeEstimate::kBytesPerNode;
  const std::size_t resident = resident_bytes();
  if (projected <= memory_budget_ && resident <= memory_budget_) return;
  const std::string measure =
      projected > memory_budget_
          ? "its " + std::to_string(progress.nodes) + " nodes would need about " +
                std::to_string(projected >> 20) + " MiB by the end of the run"
          : "the process holds " + std::to_string(resident >> 20) + " MiB";
  throw Error(ErrorCode::kResourceLimit, std::string(progress.stage) + " stopped: " + measure +
                                             ", more than the " + memory_budget_text() + " (" +
                                             what_was_done(progress) + ")");
}

double StageMonitor::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - origin_).count();
}

bool StageMonitor::past_deadline() const {
  return limits_.time_limit_seconds && elapsed() > *limits_.time_limit_seconds;
}

void StageMonitor::checkpoint(const StageProgress& progress) const {
  if (on_progress_) on_progress_(progress);
  check_memory(progress);
  if (past_deadline()) {
    throw Error(ErrorCode::kResourceLimit,
                "time limit of " + seconds_text(*limits_.time_limit_seconds) + " s reached in " +
                    std::string(progress.stage) + ": " + what_was_done(progress));
  }
}

void StageMonitor::check_time_before(std::string_view next_stage) const {
  if (past_deadline()) {
    throw Error(ErrorCode::kResourceLimit, "time limit of " +
                                               seconds_text(*limits_.time_limit_seconds) +
                                               " s reached before " + std::string(next_stage) +
                                               ", after " + seconds_text(elapsed()) + " s");
  }
}

void StageMonitor::check_nodes(std::size_t nodes, std::string_view stage) const {
  if (nodes > limits_.max_nodes) {
    throw Error(ErrorCode::kResourceLimit, std::string(stage) + " reached the limit of " +
                                               std::to_string(limits_.max_nodes) +
                                               " nodes before it finished");
  }
}

void StageMonitor::check_estimate(const SizeEstimate& estimate, std::string_view how) const {
  if (estimate.nodes == 0) return;
  // Past 10^12 the count is a figure of speech (a gap 1e-100 wide gives 10^100): say so.
  const auto count = [](std::size_t n, std::string_view unit) {
    if (n < 1'000'000'000'000) return std::to_string(n) + " " + std::string(unit);
    return "more than 10^12 " + std::string(unit);
  };
  const std::string expected = "refinement would make " +
                               (estimate.nodes < 1'000'000'000'000 ? "about " : std::string()) +
                               count(estimate.nodes, "nodes") + " (" + std::string(how) +
                               ") and need " + count(estimate.bytes >> 20, "MiB");
  if (estimate.nodes > limits_.max_nodes) {
    throw Error(ErrorCode::kResourceLimit, expected + ", more than the limit of " +
                                               std::to_string(limits_.max_nodes) +
                                               " nodes: raise the limit or coarsen the sizes");
  }
  if (memory_budget_ > 0 && estimate.bytes > memory_budget_) {
    throw Error(ErrorCode::kResourceLimit, expected + ", more than the " + memory_budget_text() +
                                               ": coarsen the sizes or lower the angle bound");
  }
}

std::size_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
}

std::size_t resident_bytes() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return 0;
  unsigned long size = 0;
  unsigned long resident = 0;
  const int read = std::fscanf(file, "%lu %lu", &size, &resident);
  std::fclose(file);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (read != 2 || page <= 0) return 0;
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(page);
}

}  // namespace planemesh
