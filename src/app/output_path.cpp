#include "tethersim/app/output_path.h"

#include <unistd.h>

#include <filesystem>

#include "tethersim/scenario/input_error.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& option, const std::string& problem) {
  throw InputError(Origin{option, 0, 0}, "", problem);
}

void CheckWritableFolder(const fs::path& folder, const std::string& option) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0) Fail(option, folder.string() + " is not a folder this user may write into");
}

}  // namespace

void CheckOutputFolder(const std::string& dir, const std::string& option) {
  if (dir.empty()) Fail(option, "names no folder");
  if (dir.find('\0') != std::string::npos) Fail(option, "holds a NUL byte");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (fs::is_symlink(fs::symlink_status(p, ec)) && !fs::exists(p, ec))
    Fail(option, "is a symbolic link that leads nowhere (or to itself)");
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) Fail(option, "exists and is not a folder");
    CheckWritableFolder(p, option);
    return;
  }
  while (!p.empty() && p != p.root_path() && !fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec)) Fail(option, "cannot create the folder: " + p.string() + " is not a folder");
  CheckWritableFolder(p, option);
}

void CheckOutputFile(const std::string& file, const std::string& option) {
  if (file.empty()) Fail(option, "names no file");
  if (file.find('\0') != std::string::npos) Fail(option, "holds a NUL byte");
  std::error_code ec;
  const fs::path p = fs::absolute(file, ec).lexically_normal();
  if (fs::is_directory(p, ec)) Fail(option, "is a folder; name the file to write");
  if (!p.has_filename()) Fail(option, "names no file");
  if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
    Fail(option, "exists and is not a regular file (a device, a FIFO or a socket); name a file to write");
  if (p.filename().string().size() > kMaxFileNameBytes)
    Fail(option, "the file's name is longer than " + std::to_string(kMaxFileNameBytes) + " bytes");
  const fs::path parent = p.parent_path();
  if (!fs::is_directory(parent, ec)) Fail(option, "cannot be written: " + parent.string() + " is not a folder");
  CheckWritableFolder(parent, option);
}

fs::path InsideFolder(const fs::path& folder, const fs::path& path) {
  std::error_code ec;
  const fs::path inside = fs::weakly_canonical(folder, ec);
  const fs::path resolved = ec ? fs::path() : fs::weakly_canonical(path, ec);
  if (ec) throw InputError(Origin{path.string(), 0, 0}, "", "cannot resolve the path: " + ec.message());
  const std::string a = inside.string() + "/", b = resolved.string();
  if (b.compare(0, a.size(), a) != 0)
    throw InputError(Origin{path.string(), 0, 0}, "", "leads outside " + folder.string() + " (to " + ShowValue(b, 120) +
                                                          "); tethersim writes only inside the folder it is given");
  return path;
}

}  // namespace tethersim
