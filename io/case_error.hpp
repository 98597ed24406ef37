// The one error a bad case file gives: where (file:line:column, or the --set option), which key,
// what is wrong and what is allowed. The runner prints it and exits with code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace tpd::io {

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tpd::io
