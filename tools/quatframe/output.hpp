// quatframe tool: standard output, every write checked.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quatframe::tool {

/// A write to standard output failed (disk full, a closed pipe, a file size limit): the run
/// fails with exit code 1, whatever it had computed.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Standard output through one buffer: text is appended with `text()` and written 64 KiB at a
/// time; `flush()` writes what is buffered, `finish()` also flushes and closes the stream. Each
/// fwrite, fflush and fclose is checked and a failure throws OutputError naming the system's
/// reason ("cannot write standard output: No space left on device").
class Output {
 public:
  explicit Output(std::FILE* stream = stdout) : stream_(stream) { buffer_.reserve(flush_at + 4096); }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  /// The buffer to append one line to; call line_done() after it.
  std::string& text() { return buffer_; }
  /// Writes the buffer out once it holds 64 KiB or more.
  void line_done() {
    if (buffer_.size() >= flush_at) flush();
  }
  void write(std::string_view s) {
    buffer_ += s;
    line_done();
  }
  /// Writes what is buffered and flushes the stream.
  void flush();
  /// flush(), then closes the stream: the last chance for a write error to show.
  void finish();

 private:
  static constexpr std::size_t flush_at = std::size_t(1) << 16;
  std::FILE* stream_;
  std::string buffer_;
  bool closed_ = false;
};

/// The tool's standard output (one per process).
Output& standard_output();

/// The one place an error message is printed: "quatframe: MESSAGE\n" on standard error, the
/// message made printable first (quatframe::detail::printable: control characters, NUL and
/// invalid UTF-8 escaped as \x1b, \0 …), so that no input byte reaches the terminal raw.
void print_error(std::string_view message);

}  // namespace quatframe::tool
