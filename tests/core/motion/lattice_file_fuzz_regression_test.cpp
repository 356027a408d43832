// Inputs the lattice fuzzer (tests/fuzz/lattice_fuzzer.cpp) found, kept as regressions: a
// user's lattice file must be refused with InputError, never with another exception.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/motion/lattice_file.hpp"

namespace tp {
namespace {

std::string regression(const std::string& name) {
  std::ifstream in(test::sourceDir() + "/tests/fuzz/regressions/" + name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A number beyond double's range (0.785398163E3974483) makes nlohmann::json throw
// json::out_of_range (406) from parse(); parseLatticeFile caught json::parse_error only and let
// it escape. It now turns every json::exception into an InputError naming the file.
TEST(LatticeFileFuzzRegression, ANumberOverflowIsAnInputError) {
  const std::string text = regression("lattice_number_overflow.json");
  ASSERT_FALSE(text.empty());
  try {
    parseLatticeFile(text, "overflow.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overflow.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tp
