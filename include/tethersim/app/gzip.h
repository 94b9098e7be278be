// gzip as a run's tables use it (timeseries.csv.gz, tether_links.csv.gz):
// a deflate stream with a fixed header (mtime 0, no file name, zlib's OS
// byte), so that the same bytes in give the same bytes out with the same
// zlib; and reading a .gz input file whole with its decompressed size
// limited. Private to tethersim (not an installed header).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace tethersim {

// zlib's level for the tables: its default (6), where the measured ratio of
// EstimateRunOutput holds.
constexpr int kGzipLevel = 6;

// Compresses a stream of bytes piece by piece; each call appends the
// compressed bytes ready so far to *out (zlib keeps at most its window).
class GzipEncoder {
 public:
  GzipEncoder();
  ~GzipEncoder();
  GzipEncoder(const GzipEncoder&) = delete;
  GzipEncoder& operator=(const GzipEncoder&) = delete;
  void Compress(const char* data, std::size_t n, std::string* out);
  // Ends the stream (the trailer's CRC and length); Compress may not follow.
  void Finish(std::string* out);

 private:
  struct State;
  std::unique_ptr<State> z_;
};

// The decompressed bytes of a gzip file (one member or several one after
// another, as `cat a.gz b.gz` makes). Throws InputError naming the file if it
// is not a regular file (CheckRegularFile), is not gzip, is damaged or cut
// short, or decompresses to more than max_bytes (a gzip bomb is refused, not
// expanded into memory).
std::string ReadGzipInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

// Whether a file name ends in ".gz".
bool IsGzipName(const std::string& path);

}  // namespace tethersim
