// Result files are written whole or not at all: to a temporary file beside
// the target, then renamed over it.
#pragma once
#include <string>

namespace unifsi {
void writeFileAtomically(const std::string& path, const std::string& content);
void makeDirectories(const std::string& dir);
}  // namespace unifsi
