// A line-oriented tokenizer for the text mesh formats: it walks a file held whole in memory,
// record by record, and turns fields into numbers with std::from_chars. It knows where every
// field starts, so every failure becomes an Error(kParse, "FILE:LINE:COL: ...") that says what
// was expected and what was found.
//
// A record is one line with at least one field. '#' starts a comment that runs to the end of
// the line; blank and comment-only lines are skipped; fields are separated by spaces, tabs or
// other ASCII whitespace; "\n" and "\r\n" both end a line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

namespace planemesh::io::detail {

// Marks [data, data + bytes) for transparent huge pages, where the system has them. The first
// touch of fresh memory costs one page fault per 4 KiB page, which on some machines (virtual
// ones especially) takes longer than parsing or formatting the bytes on that page; a huge page
// takes one fault per 2 MiB. Used on the large buffers and arrays of whole files.
void advise_huge_pages(void* data, std::size_t bytes) noexcept;

// An uninitialised byte buffer for a whole file or a large piece of one; large buffers are
// aligned to huge pages and advised as such.
class ByteBuffer {
 public:
  ByteBuffer() = default;
  explicit ByteBuffer(std::size_t capacity);
  [[nodiscard]] char* data() const { return data_.get(); }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }

 private:
  struct Free {
    void operator()(char* data) const noexcept;
  };
  std::unique_ptr<char, Free> data_;
  std::size_t capacity_ = 0;
};

// The bytes of a file, read in one go.
class FileText {
 public:
  FileText() = default;
  FileText(ByteBuffer buffer, std::size_t size) : buffer_(std::move(buffer)), size_(size) {}
  [[nodiscard]] std::string_view view() const { return {buffer_.data(), size_}; }

 private:
  ByteBuffer buffer_;
  std::size_t size_ = 0;
};

// Reads the whole file. Throws Error(kParse) naming the file and the system's reason.
FileText read_file(const std::filesystem::path& path);

// The name a field goes by in messages: "<field>" or "<field> of <item> <number>", e.g.
// "x coordinate of vertex 12". Built only when a message is needed, so passing one is free.
struct FieldName {
  const char* field;
  const char* item = nullptr;
  std::int64_t number = 0;
};

class TextScanner {
 public:
  TextScanner(std::string_view text, std::string_view source_name);

  // Moves to the next record, skipping blank and comment-only lines. False at the end of text.
  bool next_record();
  // The 1-based line of the current record, for messages about its item after parsing.
  [[nodiscard]] std::size_t record_line() const { return record_line_; }
  // True when the current record has no field left.
  [[nodiscard]] bool at_record_end();

  // Reads the next field of the current record as a decimal integer (an optional sign, digits).
  std::int64_t read_integer(const FieldName& name);
  // As read_integer, and the value must lie in [min, max].
  std::int64_t read_integer_in(const FieldName& name, std::int64_t min, std::int64_t max);
  // Reads the next field as a finite double: decimal or E-notation ("-.5E+00"); "nan", "inf"
  // and values beyond the double range are refused.
  double read_real(const FieldName& name);
  // Fails unless the current record has no field left; `record` names it ("line of vertex 3"),
  // `hint` (may be empty) is added to the message to say what the record should hold.
  void expect_record_end(const FieldName& record, std::string_view hint = {});
  // Fails unless no record is left; `after` says what the text should have ended with.
  void expect_text_end(const char* after);

  // Fails at the end of the text: a record was expected but the text ran out.
  [[noreturn]] void fail_at_end(const std::string& expected) const;
  // Fails at the start of the current record, or at the field read last.
  [[noreturn]] void fail_at_record(const std::string& message) const;
  [[noreturn]] void fail_at_last_field(const std::string& message) const;

  // Bytes from the current position to the end of the text: a bound on what the rest of the
  // file can hold, checked before trusting a count from a header.
  [[nodiscard]] std::size_t remaining_bytes() const {
    return static_cast<std::size_t>(end_ - field_);
  }

 private:
  [[noreturn]] void fail_at(const char* where, const std::string& message) const;
  // Skips whitespace to the next field of the record; null when the record has no field left.
  const char* next_field();
  [[noreturn]] void fail_bad_field(const FieldName& name, const char* field,
                                   const char* kind) const;

  const char* begin_;
  const char* end_;
  std::string_view source_name_;
  const char* next_line_;   // start of the line after the current record
  const char* line_start_;  // start of the current record's line
  const char* record_end_;  // end of the current record's content ('#', line break or end)
  const char* field_;       // scanning position inside the current record
  const char* last_field_;  // start of the field read last (for messages)
  std::size_t line_ = 0;    // lines consumed so far
  std::size_t record_line_ = 0;
};

// Describes a field for messages: "x coordinate of vertex 12".
std::string describe(const FieldName& name);
// The field text as shown in messages: quoted, cut short, non-printable bytes escaped.
std::string quote_field(std::string_view field);

}  // namespace planemesh::io::detail
