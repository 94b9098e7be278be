// Reading an input file (a scenario, a sweep, a sweep folder's JSON) whole,
// with the failures reported as InputError naming the file.
#pragma once

#include <cstddef>
#include <string>

namespace tethersim {

// Input files larger than this are refused by default (a scenario is a few
// KB; a file that never ends is refused, not read forever).
constexpr std::size_t kMaxInputFileBytes = 16u << 20;
// Mesh files may be larger (a binary STL of the largest mesh the loader takes
// is about 1 MB; a text OBJ with normals and texture coordinates more).
constexpr std::size_t kMaxMeshFileBytes = 256u << 20;

// Throws InputError unless path names a regular file (after symbolic links):
// a folder, a FIFO, a socket or a device is refused with one line, never
// opened and waited on. `what` names the kind of file expected ("a scenario
// file").
void CheckRegularFile(const std::string& path, const std::string& what);

// The file's bytes. Throws InputError if the path is not a regular file
// (CheckRegularFile), cannot be opened or read (with the system's reason) or
// is larger than max_bytes.
std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputFileBytes);

// Throws InputError at the line and column of the first byte of text that is
// not UTF-8 (YAML and JSON input must be UTF-8); `source` names the text.
void CheckUtf8(const std::string& text, const std::string& source);

// CheckUtf8, and throws InputError at the first control byte YAML forbids
// (C0 controls other than tab, line feed and carriage return, and DEL).
void CheckYamlCharacters(const std::string& text, const std::string& source);

}  // namespace tethersim
