#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::test {

// Runs f, expects an InputError, and checks that its message contains every needle.
template <class F>
void expectInputError(F&& f, std::initializer_list<std::string> needles) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& n : needles)
      EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
  }
}

}  // namespace tp::test
