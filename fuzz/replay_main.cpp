// Replays a fuzz target on its seed corpus and its regression inputs, without libFuzzer, so that
// the test suite runs them with whatever compiler and sanitizers it is built with. Linked with
// one fuzz_<target>.cpp; called as `fuzz_replay_<target> FUZZ_DIR TARGET`, it feeds every file
// of FUZZ_DIR/corpus/TARGET/ and FUZZ_DIR/regressions/TARGET/ (which may not exist yet) to
// LLVMFuzzerTestOneInput.
//
// Each input runs in a child process: a trap, an abort or a sanitizer report ends only that
// child, so the run names every failing file instead of stopping at the first one. An input that
// runs over kSecondsPerInput (every one should take milliseconds) is a hang: its child is ended
// and the file named. The run prints its slowest input.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

// Far above any input's time, in the sanitizer build on a busy machine too, and below the
// CTest timeout of a whole replay (tests/CMakeLists.txt).
constexpr unsigned kSecondsPerInput = 30;

std::vector<fs::path> input_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Runs in the child. Like libFuzzer, hands the target a heap buffer of exactly the input's size,
// never null even when empty, so that AddressSanitizer sees a read past its end.
int run_input(const fs::path& file) {
  const auto size = static_cast<std::size_t>(fs::file_size(file));
  const auto data = std::make_unique<std::uint8_t[]>(size);
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(data.get()), static_cast<std::streamsize>(size))) {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    return 1;
  }
  try {
    LLVMFuzzerTestOneInput(data.get(), size);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: uncaught exception: %s\n", file.c_str(), error.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "%s: uncaught exception of a type not derived from std::exception\n",
                 file.c_str());
    return 1;
  }
  return 0;
}

bool replay(const fs::path& file, double& seconds) {
  std::fflush(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    return false;
  }
  // exit() rather than _exit(): LeakSanitizer checks for leaks at exit. SIGALRM, left to its
  // default action, ends the child when the input runs too long.
  if (child == 0) {
    alarm(kSecondsPerInput);
    std::exit(run_input(file));
  }
  int status = 0;
  if (waitpid(child, &status, 0) != child) {
    std::perror("waitpid");
    return false;
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
    std::fprintf(stderr, "FAILED %s: still running after %u s, a hang\n", file.c_str(),
                 kSecondsPerInput);
  } else if (WIFSIGNALED(status)) {
    std::fprintf(stderr, "FAILED %s: killed by signal %d (%s)\n", file.c_str(), WTERMSIG(status),
                 strsignal(WTERMSIG(status)));
  } else {
    std::fprintf(stderr, "FAILED %s: exit status %d\n", file.c_str(), WEXITSTATUS(status));
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s FUZZ_DIR TARGET\n", argv[0]);
    return 2;
  }
  const fs::path fuzz_dir = argv[1];
  const std::string target = argv[2];
  const fs::path corpus = fuzz_dir / "corpus" / target;
  const fs::path regressions = fuzz_dir / "regressions" / target;
  std::error_code ignored;
  if (!fs::is_directory(corpus, ignored)) {
    std::fprintf(stderr, "no seed corpus at %s\n", corpus.c_str());
    return 2;
  }
  std::vector<fs::path> files = input_files(corpus);
  // A target gets a regressions folder with its first finding.
  if (fs::is_directory(regressions, ignored)) {
    const std::vector<fs::path> found = input_files(regressions);
    files.insert(files.end(), found.begin(), found.end());
  }
  std::size_t failed = 0;
  double slowest_seconds = 0.0;
  const fs::path* slowest = nullptr;
  for (const fs::path& file : files) {
    double seconds = 0.0;
    if (!replay(file, seconds)) ++failed;
    if (slowest == nullptr || seconds > slowest_seconds) {
      slowest_seconds = seconds;
      slowest = &file;
    }
  }
  std::printf("%zu passed, %zu failed", files.size() - failed, failed);
  if (slowest != nullptr) {
    std::printf("; slowest %s, %.3f s", slowest->filename().c_str(), slowest_seconds);
  }
  std::printf("\n");
  return failed == 0 ? 0 : 1;
}
