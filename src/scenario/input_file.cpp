#include "tethersim/scenario/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tethersim/scenario/input_error.h"

namespace tethersim {

std::string ReadInputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(Origin{path, 0, 0}, "", "is a folder, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Origin{path, 0, 0}, "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(Origin{path, 0, 0}, "", "cannot read the file");
  return buf.str();
}

}  // namespace tethersim
