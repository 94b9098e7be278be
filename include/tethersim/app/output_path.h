// Checks of where a command will write, made before any work starts, so that
// a long plan, sweep or run does not end in an error it could have had first.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace tethersim {

// The longest file name written (Linux's NAME_MAX less room for the
// temporary name's suffix).
constexpr std::size_t kMaxFileNameBytes = 240;

// Throws InputError (origin `option`, e.g. "--out results") unless dir is an
// existing folder or can be created: the nearest existing path above it must
// be a folder this process may write into.
void CheckOutputFolder(const std::string& dir, const std::string& option);

// Throws InputError unless file can be written: not an existing folder, in an
// existing folder this process may write into.
void CheckOutputFile(const std::string& file, const std::string& option);

// path (inside folder, by its name) as it is, after throwing InputError if it
// leads outside folder once symbolic links are followed: nothing a folder
// says makes tethersim write outside it.
std::filesystem::path InsideFolder(const std::filesystem::path& folder, const std::filesystem::path& path);

}  // namespace tethersim
