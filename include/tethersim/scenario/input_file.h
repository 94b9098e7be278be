// Reading an input file (a scenario or a sweep) whole, with the failures
// reported as InputError naming the file.
#pragma once

#include <string>

namespace tethersim {

// The file's bytes. Throws InputError if the path is a folder, cannot be
// opened (with the system's reason) or cannot be read; `what` names the kind
// of file expected, for the folder message ("a scenario file").
std::string ReadInputFile(const std::string& path, const std::string& what);

}  // namespace tethersim
