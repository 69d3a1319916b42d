// Progress reports and run limits of the long stages (boundary recovery, refinement,
// improvement). generate() makes one StageMonitor from MeshOptions::observer and
// MeshOptions::limits and hands it to those stages; a stage called alone takes none and pays
// nothing.
//
// A loop calls due() once per iteration: a counter, decremented and compared. Every kInterval
// iterations it is true and the loop calls checkpoint(), which reads the clock, reports progress
// and enforces the time limit. Stages whose iterations are coarse (improvement sweeps) call
// checkpoint() directly.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace planemesh {

struct StageProgress {
  std::string_view stage;  // "boundary recovery", "refinement", "improvement"
  std::size_t done = 0;    // counted in `unit`
  std::size_t total = 0;   // an estimate of `done` at the stage's end; 0 when none exists
  std::string_view unit;   // "segments", "nodes", "sweeps"
  std::size_t nodes = 0;   // nodes of the mesh now (the enclosing rectangle's corners excluded)
  int pass = 0;            // improvement: the pass running, from 1
  int passes = 0;          // improvement: the passes planned (the most, until stable)
};

struct RunLimits {
  // Wall-clock seconds from time_origin (default: the start of generate()); past it the stage
  // that is running throws Error(kResourceLimit) saying where it stopped and what it had done.
  std::optional<double> time_limit_seconds;
  std::optional<std::chrono::steady_clock::time_point> time_origin;
  // Nodes of the output mesh. Refinement is refused when its estimate exceeds this, and stopped
  // by an Error(kResourceLimit) when it would add the node past it.
  std::size_t max_nodes = std::numeric_limits<std::size_t>::max();
  // Keep the run within memory: refuse a refinement whose estimated memory exceeds the budget,
  // and stop a stage (Error(kResourceLimit)) once the nodes it has made would need more by the
  // end of the run, or the process's resident set has grown past it (a stage checks at its
  // checkpoints). The budget is
  // max_memory_bytes, or the machine's physical memory when that is 0.
  bool check_memory = true;
  std::size_t max_memory_bytes = 0;
};

// The refinement's expected size, computed before it allocates (see refine.hpp).
struct SizeEstimate {
  std::size_t nodes = 0;  // 0: no estimate (no area bound: only angles refine)
  std::size_t bytes = 0;  // peak memory of the run with that many nodes
  // Peak memory per output node: 336 bytes measured (maximum resident set) on a default run of
  // 510k nodes, where the triangulation, the output mesh and the renumbering's arrays exist
  // together; rounded up for the allocators' slack.
  static constexpr std::size_t kBytesPerNode = 400;
};

class StageMonitor {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::uint32_t kInterval = 4096;

  StageMonitor() = default;  // no reports, no limits
  StageMonitor(std::function<void(const StageProgress&)> on_progress, const RunLimits& limits,
               Clock::time_point origin);

  // One iteration of a loop; true every kInterval calls, when the caller calls checkpoint().
  [[nodiscard]] bool due() {
    if (--countdown_ > 0) return false;
    countdown_ = kInterval;
    return true;
  }
  // Reports `progress` and throws Error(kResourceLimit) when the time limit has passed or the
  // memory budget is exceeded (see RunLimits).
  void checkpoint(const StageProgress& progress) const;
  // Between stages: throws when the time limit has passed before `next_stage` began.
  void check_time_before(std::string_view next_stage) const;
  // Throws Error(kResourceLimit) when `nodes` exceed max_nodes.
  void check_nodes(std::size_t nodes, std::string_view stage) const;
  // Throws Error(kResourceLimit) when the estimate exceeds max_nodes or physical memory; `how`
  // says where the estimate comes from.
  void check_estimate(const SizeEstimate& estimate, std::string_view how) const;
  [[nodiscard]] std::size_t max_nodes() const { return limits_.max_nodes; }
  // The memory budget in bytes; 0 when memory is not checked.
  [[nodiscard]] std::size_t memory_budget() const { return memory_budget_; }

 private:
  [[nodiscard]] bool past_deadline() const;
  [[nodiscard]] double elapsed() const;
  void check_memory(const StageProgress& progress) const;
  [[nodiscard]] std::string memory_budget_text() const;

  std::function<void(const StageProgress&)> on_progress_;
  RunLimits limits_;
  std::size_t memory_budget_ = 0;
  Clock::time_point origin_{};
  std::uint32_t countdown_ = kInterval;
};

// Physical memory of the machine in bytes; 0 when it cannot be read.
[[nodiscard]] std::size_t physical_memory_bytes();

// The resident set of the process now, in bytes; 0 when it cannot be read.
[[nodiscard]] std::size_t resident_bytes();

}  // namespace planemesh
