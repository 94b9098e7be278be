#include "disk_space.h"

#include <sys/statvfs.h>

#include <cstdio>
#include <stdexcept>

#include "tethersim/scenario/input_error.h"

namespace tethersim {

namespace fs = std::filesystem;

std::uint64_t FreeBytesAt(const fs::path& path) {
  fs::path p = fs::absolute(path);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  struct statvfs st {};
  if (::statvfs(p.c_str(), &st) != 0) throw std::runtime_error("cannot read the free space of " + p.string());
  return static_cast<std::uint64_t>(st.f_bavail) * static_cast<std::uint64_t>(st.f_frsize);
}

void RefuseWithoutRoom(const std::string& where, const std::string& what, double estimate_bytes, const fs::path& dir) {
  const double free_bytes = static_cast<double>(FreeBytesAt(dir));
  if (estimate_bytes > free_bytes)
    throw InputError(Origin{where, 0, 0}, "", what + " estimated output, " + ShowBytes(estimate_bytes) + ", is more than the " +
                                                  ShowBytes(free_bytes) + " free there: keep less (output.timeseries, "
                                                  "output.rate_hz, output.tether_links, output.compress) or pass "
                                                  "--ignore-disk-space");
}

std::string ShowBytes(double bytes) {
  static const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return buf;
}

std::string ShowSeconds(double s) {
  char buf[48];
  if (s >= 7200) {
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  } else if (s >= 120) {
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  }
  return buf;
}

}  // namespace tethersim
