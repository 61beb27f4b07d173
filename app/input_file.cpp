#include "app/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string_view>

#include "frontends/read_program.hpp"

namespace labansim::app {
namespace {

Diagnostic file_error(const std::string& path, std::string message) {
  Diagnostic d;
  d.file = path;
  d.message = std::move(message);
  return d;
}

Result<InputText> fail(const std::string& path, std::string message) {
  Diagnostics d;
  d.add(file_error(path, std::move(message)));
  return failure(std::move(d));
}

std::string reason(int err) { return std::strerror(err); }

/// Closes the descriptor on every path out of read_input.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Choice (docs/cli.md): a leading byte-order mark is skipped, with a note, rather than read as
// three bytes no reader accepts.
void skip_byte_order_mark(const std::string& path, InputText& in) {
  static constexpr std::string_view kMark = "\xEF\xBB\xBF";
  if (std::string_view(in.text).substr(0, 3) != kMark) return;
  in.text.erase(0, 3);
  Diagnostic d =
      file_error(path, "the file begins with a UTF-8 byte-order mark (EF BB BF), skipped");
  d.position = {1, 1};
  in.notes.add(std::move(d));
}

// Choice (docs/cli.md): a CR not followed by LF ends a line, as old Mac files meant it.
void read_lone_carriage_returns(const std::string& path, InputText& in) {
  std::size_t first = std::string::npos;
  for (std::size_t i = 0; i < in.text.size(); ++i) {
    if (in.text[i] != '\r' || (i + 1 < in.text.size() && in.text[i + 1] == '\n')) continue;
    if (first == std::string::npos) first = i;
    in.text[i] = '\n';
  }
  if (first == std::string::npos) return;
  Diagnostic d = file_error(path,
                            "the file ends lines with a lone CR (old Mac line ends), read "
                            "as line ends");
  d.position = position_of_offset(in.text, first);
  in.notes.add(std::move(d));
}

}  // namespace

Result<InputText> read_input(const std::string& path, std::size_t max_bytes,
                             const std::string& option) {
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) return fail(path, "cannot open the file: " + reason(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) return fail(path, "cannot read the file: " + reason(errno));
  if (S_ISDIR(st.st_mode)) return fail(path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode))
    return fail(path, "is not a regular file");
  InputText in;
  if (S_ISREG(st.st_mode))
    in.text.reserve(std::min(static_cast<std::size_t>(st.st_size), max_bytes + 1));
  char chunk[1 << 16];
  while (in.text.size() <= max_bytes) {
    const auto n = ::read(file.fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(path, "cannot read the file: " + reason(errno));
    if (n == 0) break;
    in.text.append(chunk, static_cast<std::size_t>(n));
  }
  if (in.text.size() > max_bytes) {
    // Positioned where reading stopped, as the readers' own limit is (an input error, exit 1).
    const std::string size = S_ISREG(st.st_mode)
                                 ? "is " + std::to_string(st.st_size) + " bytes long, over"
                                 : "is longer than";
    Diagnostic d = file_error(path, "the file " + size + " the input limit of " +
                                        std::to_string(max_bytes) + " bytes (raise it with " +
                                        option + " BYTES); reading stops here");
    d.position = position_of_offset(in.text, max_bytes);
    Diagnostics all;
    all.add(std::move(d));
    return failure(std::move(all));
  }
  skip_byte_order_mark(path, in);
  read_lone_carriage_returns(path, in);
  return in;
}

std::optional<std::string> read_input_or_report(const std::string& path, std::size_t max_bytes,
                                                std::ostream& err, int& exit_code) {
  auto in = read_input(path, max_bytes);
  if (!in) {
    err << in.error().render();
    exit_code = in.error().front().position.line > 0 ? 1 : 2;
    return std::nullopt;
  }
  err << frontends::render_warnings(in.value().notes, in.value().text);
  return std::move(in).value().text;
}

}  // namespace labansim::app
