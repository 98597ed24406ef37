// The unit tests' check of a refused case: the call throws io::CaseError and its message names every
// one of `parts` (the key, and what is allowed); a call that does not throw is a failure named `what`.
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "io/case_error.hpp"

namespace tpd::test {

template <class Call>
void expect_case_error(Call&& call, std::initializer_list<std::string> parts, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "accepted: " << what;
  } catch (const io::CaseError& e) {
    const std::string m = e.what();
    for (const std::string& part : parts) EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' not in: " << m;
  }
}

}  // namespace tpd::test
