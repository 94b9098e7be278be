// Reading an input file (a scenario, a sweep, a sweep folder's JSON) whole,
// with the failures reported as InputError naming the file.
#pragma once

#include <cstddef>
#include <string>

namespace tethersim {

// Input files larger than this are refused (a scenario is a few KB; a
// special file such as /dev/zero never ends).
constexpr std::size_t kMaxInputFileBytes = 16u << 20;

// The file's bytes. Throws InputError if the path is a folder, cannot be
// opened or read (with the system's reason) or is larger than
// kMaxInputFileBytes; `what` names the kind of file expected, for the folder
// message ("a scenario file").
std::string ReadInputFile(const std::string& path, const std::string& what);

// Throws InputError at the line and column of the first byte of text that is
// not UTF-8 (YAML and JSON input must be UTF-8); `source` names the text.
void CheckUtf8(const std::string& text, const std::string& source);

}  // namespace tethersim
