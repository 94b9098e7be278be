#include "tethersim/scenario/input_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "tethersim/scenario/input_error.h"

namespace tethersim {

std::string ReadInputFile(const std::string& path, const std::string& what) {
  const Origin where{path, 0, 0};
  if (path.empty()) throw InputError(Origin{"''", 0, 0}, "", "an empty path names no file");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(where, "", "is a folder, not " + what);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(where, "", std::string("cannot open: ") + std::strerror(errno));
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
    if (text.size() > kMaxInputFileBytes) {
      ::close(fd);
      throw InputError(where, "", "is larger than " + std::to_string(kMaxInputFileBytes >> 20) + " MiB, not " + what);
    }
  }
  ::close(fd);
  return text;
}

void CheckUtf8(const std::string& text, const std::string& source) {
  const std::size_t bad = Utf8PrefixLength(text);
  if (bad == text.size()) return;
  const std::size_t line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
  const std::size_t col_start = line_start == std::string::npos || bad == 0 ? 0 : line_start + 1;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n'));
  const int column = 1 + static_cast<int>(bad - col_start);
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[bad]));
  throw InputError(Origin{source, line, column}, "", std::string("is not UTF-8 text (byte ") + byte + ")");
}

}  // namespace tethersim
