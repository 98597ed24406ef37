// The error of an output that could not be written (disk full, file too large, folder gone): names the
// file. The runner prints it and exits with code 2; no temporary file is left behind.
#pragma once
#include <stdexcept>
#include <string>

namespace tpd::io {

class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tpd::io
