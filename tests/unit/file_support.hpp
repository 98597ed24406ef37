// Files in the unit tests: a file's whole text, for comparing outputs byte for byte.
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tpd::test {

inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tpd::test
