#include "tethersim/app/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tethersim/app/gzip.h"

namespace tethersim {
namespace {
std::string TempName(const std::string& path) {
  std::filesystem::path p(path);
  // The name cut to 200 bytes, so that the temporary name stays under NAME_MAX.
  std::string name = ".";
  name.append(p.filename().string(), 0, 200).append(".tmp-").append(std::to_string(::getpid()));
  return (p.parent_path() / name).string();
}
[[noreturn]] void Fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}
}  // namespace

AtomicFile::AtomicFile(std::string final_path, bool gzip)
    : final_path_(std::move(final_path)), temp_path_(TempName(final_path_)) {
  if (gzip) gzip_ = std::make_unique<GzipEncoder>();
  // A new file, never through a symbolic link: a folder someone sent may hold
  // a link at the temporary name that leads elsewhere (it is removed, not
  // followed), or a file left by a killed process with the same pid.
  int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == EEXIST && ::unlink(temp_path_.c_str()) == 0)
    fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot create", temp_path_);
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    Fail("cannot create", temp_path_);
  }
  static constexpr std::size_t kBuffer = 1 << 20;
  std::setvbuf(f_, nullptr, _IOFBF, kBuffer);
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicFile::Write(const char* data, std::size_t n) {
  if (!f_) throw std::logic_error("AtomicFile: write after flush " + temp_path_);
  if (gzip_) {
    packed_.clear();
    gzip_->Compress(data, n, &packed_);
    data = packed_.data();
    n = packed_.size();
  }
  if (std::fwrite(data, 1, n, f_) != n) Fail("cannot write", temp_path_);
}

void AtomicFile::Flush() {
  if (!f_) return;
  if (gzip_) {
    packed_.clear();
    gzip_->Finish(&packed_);
    if (std::fwrite(packed_.data(), 1, packed_.size(), f_) != packed_.size()) Fail("cannot write", temp_path_);
  }
  const bool ok = std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const int err = errno;
  std::fclose(f_);
  f_ = nullptr;
  errno = err;
  if (!ok) Fail("cannot write", temp_path_);
}

void AtomicFile::Commit() { CommitAs(final_path_); }

void AtomicFile::CommitAs(const std::string& path) {
  Flush();
  if (std::rename(temp_path_.c_str(), path.c_str()) != 0) Fail("cannot rename to", path);
  committed_ = true;
}

void CommitTogether(const std::vector<std::pair<AtomicFile*, std::string>>& files) {
  for (const auto& [f, path] : files) f->Flush();
  std::vector<std::string> done;
  try {
    for (const auto& [f, path] : files) {
      f->CommitAs(path);
      done.push_back(path);
    }
  } catch (...) {
    for (const std::string& p : done) std::remove(p.c_str());
    throw;
  }
}

bool IsOthersTemporaryName(const std::string& name) {
  const std::size_t tmp = name.rfind(".tmp-");
  return name.size() > 1 && name[0] == '.' && tmp != std::string::npos && tmp + 5 < name.size() &&
         name.find_first_not_of("0123456789", tmp + 5) == std::string::npos &&
         name.compare(tmp + 5, std::string::npos, std::to_string(::getpid())) != 0;
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.Write(text);
  f.Commit();
}

}  // namespace tethersim
