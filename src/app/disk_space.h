// The free space of a file system, for refusing output it cannot hold, and
// byte counts and durations shown to people.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace tethersim {

// Bytes an unprivileged writer may still use on the file system that holds
// path, or would hold it: its nearest existing ancestor is asked.
std::uint64_t FreeBytesAt(const std::filesystem::path& path);

// Throws an InputError at `where` when estimate_bytes, what `what` will
// write ("the sweep's", "the 12 runs'"), exceeds the free space at dir: both
// numbers, the keys that keep less, and the flag that goes on anyway.
void RefuseWithoutRoom(const std::string& where, const std::string& what, double estimate_bytes,
                       const std::filesystem::path& dir);

// "12.3 GB", "850 kB", "17 B" (powers of 1000).
std::string ShowBytes(double bytes);

// "12.3 s", "4.5 min", "10.8 h" (hours from 2 h, minutes from 2 min).
std::string ShowSeconds(double s);

}  // namespace tethersim
