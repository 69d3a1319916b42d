#include "io/text_scanner.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <system_error>

#include "planemesh/error.hpp"

namespace planemesh::io::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// An input that cannot be read is the input's problem like a malformed one (kParse, exit code 1
// of the tool), not an output that could not be written (kIo).
[[noreturn]] void fail_io(const std::filesystem::path& path, const char* action, int error) {
  throw Error(ErrorCode::kParse, "cannot " + std::string(action) + " " + path.string() + ": " +
                                     std::generic_category().message(error));
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { ::close(fd_); }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

void advise_huge_pages(void* data, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  if (bytes < kHuge) return;
  // Only whole pages inside the range, so that no neighbouring allocation is affected.
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

ByteBuffer::ByteBuffer(std::size_t capacity) : capacity_(capacity) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  constexpr std::size_t kLarge = std::size_t{1} << 20;
  void* memory = nullptr;
  if (capacity >= kLarge) {
    // Rounded up to whole huge pages: aligned_alloc wants a multiple of the alignment.
    const std::size_t rounded = (capacity + kHuge - 1) / kHuge * kHuge;
    memory = std::aligned_alloc(kHuge, rounded);
    if (memory != nullptr) advise_huge_pages(memory, rounded);
  } else {
    memory = std::malloc(std::max<std::size_t>(capacity, 1));
  }
  if (memory == nullptr) throw std::bad_alloc();
  data_.reset(static_cast<char*>(memory));
}

void ByteBuffer::Free::operator()(char* data) const noexcept {
  std::free(data);
}

FileText read_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_io(path, "open", errno);
  const FileDescriptor file(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0) fail_io(path, "read", errno);
  if (S_ISDIR(info.st_mode)) fail_io(path, "read", EISDIR);

  // One byte more than the announced size, so that the read reaching the end returns 0 without
  // a reallocation; files whose size is unknown (pipes) grow the buffer as they are read.
  const std::size_t announced = S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0;
  ByteBuffer buffer(std::max<std::size_t>(announced + 1, 1 << 16));
  std::size_t size = 0;
  for (;;) {
    if (size == buffer.capacity()) {
      ByteBuffer bigger(buffer.capacity() * 2);
      std::memcpy(bigger.data(), buffer.data(), size);
      buffer = std::move(bigger);
    }
    const ssize_t got = ::read(fd, buffer.data() + size, buffer.capacity() - size);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail_io(path, "read", errno);
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  return {std::move(buffer), size};
}

std::string describe(const FieldName& name) {
  std::string text = name.field;
  if (name.item != nullptr) {
    text += " of ";
    text += name.item;
    text += ' ';
    text += std::to_string(name.number);
  }
  return text;
}

std::string quote_field(std::string_view field) {
  constexpr std::size_t kShown = 40;
  std::string text = "'";
  for (const char c : field.substr(0, kShown)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      text += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      text += "\\x";
      text += kHex[byte >> 4];
      text += kHex[byte & 15];
    }
  }
  text += field.size() > kShown ? "...'" : "'";
  return text;
}

TextScanner::TextScanner(std::string_view text, std::string_view source_name)
    : begin_(text.data()),
      end_(text.data() + text.size()),
      source_name_(source_name),
      next_line_(begin_),
      line_start_(begin_),
      record_end_(begin_),
      field_(begin_),
      last_field_(begin_) {}

bool TextScanner::next_record() {
  while (next_line_ < end_) {
    ++line_;
    const char* start = next_line_;
    const auto* newline =
        static_cast<const char*>(std::memchr(start, '\n', static_cast<std::size_t>(end_ - start)));
    const char* line_end = newline != nullptr ? newline : end_;
    next_line_ = newline != nullptr ? newline + 1 : end_;
    const auto* hash = static_cast<const char*>(
        std::memchr(start, '#', static_cast<std::size_t>(line_end - start)));
    const char* content_end = hash != nullptr ? hash : line_end;
    const char* p = start;
    while (p < content_end && is_space(*p)) ++p;
    if (p == content_end) continue;
    line_start_ = start;
    record_line_ = line_;
    record_end_ = content_end;
    field_ = p;
    last_field_ = p;
    return true;
  }
  line_start_ = record_end_ = field_ = last_field_ = end_;
  return false;
}

const char* TextScanner::next_field() {
  const char* p = field_;
  while (p < record_end_ && is_space(*p)) ++p;
  field_ = p;
  return p < record_end_ ? p : nullptr;
}

bool TextScanner::at_record_end() {
  return next_field() == nullptr;
}

std::int64_t TextScanner::read_integer(const FieldName& name) {
  const char* field = next_field();
  if (field == nullptr)
    fail_at(field_, "expected the " + describe(name) + ", found the end of the line");
  last_field_ = field;
  // from_chars takes no '+'; a sign must be followed by a digit, so "+-1" is still refused.
  const char* digits = field;
  if (*digits == '+' && digits + 1 < record_end_ && digits[1] != '-') ++digits;
  std::int64_t value = 0;
  const auto [stop, error] = std::from_chars(digits, record_end_, value);
  if (error == std::errc() && (stop == record_end_ || is_space(*stop))) {
    field_ = stop;
    return value;
  }
  if (error == std::errc::result_out_of_range && (stop == record_end_ || is_space(*stop))) {
    fail_bad_field(name, field, "an integer in the 64-bit range");
  }
  fail_bad_field(name, field, "an integer");
}

std::int64_t TextScanner::read_integer_in(const FieldName& name, std::int64_t min,
                                          std::int64_t max) {
  const std::int64_t value = read_integer(name);
  if (value < min || value > max) {
    fail_at(last_field_, "expected the " + describe(name) + " from " + std::to_string(min) +
                             " to " + std::to_string(max) + ", found " + std::to_string(value));
  }
  return value;
}

double TextScanner::read_real(const FieldName& name) {
  const char* field = next_field();
  if (field == nullptr)
    fail_at(field_, "expected the " + describe(name) + ", found the end of the line");
  last_field_ = field;
  const char* digits = field;
  if (*digits == '+' && digits + 1 < record_end_ && digits[1] != '-' && digits[1] != '+') ++digits;
  double value = 0.0;
  const auto [stop, error] = std::from_chars(digits, record_end_, value);
  const bool whole_field = stop == record_end_ || is_space(*stop);
  if (error == std::errc() && whole_field) {
    if (!std::isfinite(value)) fail_bad_field(name, field, "a finite number");
    field_ = stop;
    return value;
  }
  if (error == std::errc::result_out_of_range && whole_field) {
    fail_bad_field(name, field, "a number within the range of a double");
  }
  fail_bad_field(name, field, "a number");
}

void TextScanner::expect_record_end(const FieldName& record, std::string_view hint) {
  const char* field = next_field();
  if (field == nullptr) return;
  last_field_ = field;
  const char* stop = field;
  while (stop < record_end_ && !is_space(*stop)) ++stop;
  std::string message = "expected the end of the " + describe(record) + ", found an extra field " +
                        quote_field({field, static_cast<std::size_t>(stop - field)});
  if (!hint.empty()) {
    message += " (";
    message += hint;
    message += ')';
  }
  fail_at(field, message);
}

void TextScanner::expect_text_end(const char* after) {
  if (!next_record()) return;
  const char* stop = field_;
  while (stop < record_end_ && !is_space(*stop)) ++stop;
  fail_at(field_, std::string("expected the end of the file after ") + after + ", found " +
                      quote_field({field_, static_cast<std::size_t>(stop - field_)}));
}

void TextScanner::fail_at_end(const std::string& expected) const {
  fail_at(end_, "unexpected end of file: expected " + expected);
}

void TextScanner::fail_at_record(const std::string& message) const {
  const char* start = line_start_;
  while (start < record_end_ && is_space(*start)) ++start;
  fail_at(start, message);
}

void TextScanner::fail_at_last_field(const std::string& message) const {
  fail_at(last_field_, message);
}

void TextScanner::fail_bad_field(const FieldName& name, const char* field, const char* kind) const {
  const char* stop = field;
  while (stop < record_end_ && !is_space(*stop)) ++stop;
  fail_at(field, "expected the " + describe(name) + " (" + kind + "), found " +
                     quote_field({field, static_cast<std::size_t>(stop - field)}));
}

void TextScanner::fail_at(const char* where, const std::string& message) const {
  // `where` may lie past the current record (the end of the text): its line and column are
  // counted afresh, which a failure, being rare, can afford.
  std::int64_t line = 1;
  const char* line_start = begin_;
  for (const char* p = begin_; p < where;) {
    const auto* newline =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(where - p)));
    if (newline == nullptr) break;
    ++line;
    line_start = p = newline + 1;
  }
  const std::int64_t column = where - line_start + 1;
  throw Error(ErrorCode::kParse, std::string(source_name_) + ":" + std::to_string(line) + ":" +
                                     std::to_string(column) + ": " + message);
}

}  // namespace planemesh::io::detail
