#include "tethersim/app/gzip.h"

#include <zlib.h>

#include <stdexcept>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"

namespace tethersim {
namespace {

constexpr int kGzipWindowBits = 15 + 16;   // a 32 KiB window and a gzip (not zlib) wrapper
constexpr std::size_t kChunk = 1 << 16;

}  // namespace

struct GzipEncoder::State {
  z_stream z{};
  bool finished = false;
};

GzipEncoder::GzipEncoder() : z_(std::make_unique<State>()) {
  // No deflateSetHeader: zlib writes mtime 0, no name, no comment.
  if (deflateInit2(&z_->z, kGzipLevel, Z_DEFLATED, kGzipWindowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib: deflateInit2 failed");
}

GzipEncoder::~GzipEncoder() { deflateEnd(&z_->z); }

namespace {

void Deflate(z_stream& z, const char* data, std::size_t n, int flush, std::string* out) {
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
  z.avail_in = static_cast<uInt>(n);
  unsigned char buf[kChunk];
  int rc = Z_OK;
  do {
    z.next_out = buf;
    z.avail_out = sizeof buf;
    rc = deflate(&z, flush);
    if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib: deflate failed");
    out->append(reinterpret_cast<const char*>(buf), sizeof buf - z.avail_out);
  } while (z.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
}

}  // namespace

void GzipEncoder::Compress(const char* data, std::size_t n, std::string* out) {
  if (z_->finished) throw std::logic_error("GzipEncoder: Compress after Finish");
  // avail_in is 32 bits: larger pieces go in parts.
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  for (std::size_t done = 0; done < n; done += kPiece) {
    const std::size_t k = std::min(kPiece, n - done);
    Deflate(z_->z, data + done, k, Z_NO_FLUSH, out);
  }
}

void GzipEncoder::Finish(std::string* out) {
  if (z_->finished) return;
  Deflate(z_->z, nullptr, 0, Z_FINISH, out);
  z_->finished = true;
}

bool IsGzipName(const std::string& path) {
  return path.ends_with(".gz");
}

std::string ReadGzipInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const Origin where{path, 0, 0};
  // The compressed bytes are never more than the limit for gzip that keeps
  // within it (deflate adds at most a few bytes per 16 KiB block).
  const std::string packed = ReadInputFile(path, what, max_bytes + (max_bytes >> 10) + 1024);
  if (packed.size() < 2 || static_cast<unsigned char>(packed[0]) != 0x1f || static_cast<unsigned char>(packed[1]) != 0x8b)
    throw InputError(where, "", "is not gzip data (a .gz file starts with the bytes 1f 8b), not " + what);
  z_stream z{};
  if (inflateInit2(&z, kGzipWindowBits) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");
  std::string text;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  z.avail_in = static_cast<uInt>(packed.size());
  unsigned char buf[kChunk];
  auto fail = [&](const std::string& why) {
    inflateEnd(&z);
    throw InputError(where, "", why);
  };
  for (;;) {
    z.next_out = buf;
    z.avail_out = sizeof buf;
    const int rc = inflate(&z, Z_NO_FLUSH);
    if (rc == Z_DATA_ERROR || rc == Z_NEED_DICT)
      fail(std::string("damaged gzip data (") + (z.msg ? z.msg : "invalid") + "), not " + what);
    if (rc == Z_MEM_ERROR) fail("zlib ran out of memory reading it");
    text.append(reinterpret_cast<const char*>(buf), sizeof buf - z.avail_out);
    if (text.size() > max_bytes)
      fail("decompresses to more than " + std::to_string(max_bytes >> 20) + " MiB, not " + what);
    if (rc == Z_STREAM_END) {
      if (z.avail_in == 0) break;
      // Another member follows (concatenated .gz files); anything else is not gzip.
      if (z.avail_in < 2 || z.next_in[0] != 0x1f || z.next_in[1] != 0x8b)
        fail("has bytes after the end of its gzip data, not " + what);
      if (inflateReset(&z) != Z_OK) fail("damaged gzip data");
      continue;
    }
    if (rc == Z_BUF_ERROR || (rc == Z_OK && z.avail_in == 0 && z.avail_out != 0))
      fail("is cut short (the gzip data ends before its trailer), not " + what);
  }
  inflateEnd(&z);
  return text;
}

}  // namespace tethersim
