#include "output.hpp"

#include <cerrno>
#include <cstring>

#include <quatframe/error.hpp>

namespace quatframe::tool {
namespace {

[[noreturn]] void failed(int error) {
  throw OutputError(std::string("cannot write standard output: ") +
                    (error != 0 ? std::strerror(error) : "the write failed"));
}

}  // namespace

void Output::flush() {
  if (closed_) return;
  errno = 0;
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), stream_) != buffer_.size()) failed(errno);
  buffer_.clear();
  if (std::fflush(stream_) != 0 || std::ferror(stream_) != 0) failed(errno);
}

void Output::finish() {
  if (closed_) return;
  flush();
  closed_ = true;
  errno = 0;
  if (std::fclose(stream_) != 0) failed(errno);
}

void print_error(std::string_view message) {
  const std::string line = "quatframe: " + ::quatframe::detail::printable(message) + "\n";
  (void)std::fwrite(line.data(), 1, line.size(), stderr);  // nowhere left to report a failure
}

Output& standard_output() {
  static Output out(stdout);
  return out;
}

}  // namespace quatframe::tool
