#include "tethersim/scenario/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "tethersim/scenario/input_error.h"

namespace tethersim {

namespace {

const char* KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

}  // namespace

void CheckRegularFile(const std::string& path, const std::string& what) {
  const Origin where{path, 0, 0};
  if (path.empty()) throw InputError(Origin{"''", 0, 0}, "", "an empty path names no file");
  if (path.find('\0') != std::string::npos) throw InputError(where, "", "the path holds a NUL byte");
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw InputError(where, "", std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(where, "", "is a folder, not " + what);
  if (!S_ISREG(st.st_mode)) throw InputError(where, "", std::string("is ") + KindOf(st.st_mode) + ", not " + what + " (a regular file)");
}

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const Origin where{path, 0, 0};
  CheckRegularFile(path, what);
  // O_NONBLOCK: should the path become a FIFO after the check, opening it
  // does not wait for a writer (and fstat below refuses it).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(where, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st{};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(where, "", std::string("is ") + KindOf(st.st_mode) + ", not " + what + " (a regular file)");
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(where, "", std::string("cannot read: ") + std::strerror(err));
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      throw InputError(where, "", "is larger than " + std::to_string(max_bytes >> 20) + " MiB, not " + what);
    }
  }
  ::close(fd);
  return text;
}

namespace {

[[noreturn]] void FailAtByte(const std::string& text, std::size_t bad, const std::string& source, const std::string& what) {
  const std::size_t line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
  const std::size_t col_start = line_start == std::string::npos || bad == 0 ? 0 : line_start + 1;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n'));
  const int column = 1 + static_cast<int>(bad - col_start);
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[bad]));
  throw InputError(Origin{source, line, column}, "", what + " (byte " + byte + ")");
}

}  // namespace

void CheckUtf8(const std::string& text, const std::string& source) {
  const std::size_t bad = Utf8PrefixLength(text);
  if (bad != text.size()) FailAtByte(text, bad, source, "is not UTF-8 text");
}

void CheckYamlCharacters(const std::string& text, const std::string& source) {
  CheckUtf8(text, source);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      FailAtByte(text, i, source, c == 0 ? "holds a NUL byte, which YAML text cannot" : "holds a control character, which YAML text cannot");
  }
}

}  // namespace tethersim
