// Files that appear whole or not at all: written beside the target under a
// temporary name, flushed, then renamed over it; gzip-compressed as they are
// written when asked (a run's tables under output.compress).
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tethersim {

class GzipEncoder;

// Whether file_name is the temporary name of a file another process was
// writing (".<name>.tmp-<pid>", the pid not this process's): what a killed
// run leaves behind.
bool IsOthersTemporaryName(const std::string& file_name);

// Writes text to path atomically. Throws std::runtime_error on failure.
void WriteFileAtomic(const std::string& path, const std::string& text);

// A file written in pieces under a temporary name; Commit() renames it to its
// final name. Destroyed uncommitted, the temporary file is removed. With
// gzip, the bytes written are compressed on the way (streamed: never held
// whole) and the gzip stream is ended by Flush.
class AtomicFile {
 public:
  explicit AtomicFile(std::string final_path, bool gzip = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(const char* data, std::size_t n);
  void Write(const std::string& s) { Write(s.data(), s.size()); }
  // Flushes, syncs and renames to final_path (or to another name, e.g. a
  // ".partial" file for a run that stopped early).
  void Commit();
  void CommitAs(const std::string& path);
  // Flushes, syncs and closes the temporary file; Commit then only renames.
  void Flush();
  const std::string& final_path() const { return final_path_; }

 private:
  std::string final_path_;
  std::string temp_path_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
  std::unique_ptr<GzipEncoder> gzip_;
  std::string packed_;   // compressed bytes on their way to f_
};

// Commits files that belong together (a run's CSV and its summary): all are
// written out first, then renamed in order; if a rename fails, the ones
// already renamed are removed, so no half of the set looks complete.
void CommitTogether(const std::vector<std::pair<AtomicFile*, std::string>>& files);

}  // namespace tethersim
