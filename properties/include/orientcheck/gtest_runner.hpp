// orientcheck/gtest_runner.hpp — registers every property of a backend as a GoogleTest test.
//
// Each property becomes the test <suite>.<id> (dots and brackets of the id turned into
// underscores, so CTest and gtest filters can name it). A property the backend cannot run is
// skipped with its n/a reason (visible in the output, never silent). A property marked
// expected_to_fail (a known-defective method kept on purpose) must fail, and its shrunk
// counterexample is printed.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "registry.hpp"

namespace orientcheck {

inline std::string gtest_name(const std::string& id) {
  std::string s;
  for (char c : id) {
    if (c == '.' || c == '[' || c == '-') s += '_';
    else if (c == ']' || c == ' ') continue;
    else s += c;
  }
  return s;
}

class PropertyTest : public ::testing::Test {
 public:
  PropertyTest(Property p, std::string suite) : p_(std::move(p)), suite_(std::move(suite)) {}
  void TestBody() override {
    const Outcome o = run(p_, suite_ + "/" + p_.id);
    switch (o.status) {
      case Status::not_applicable:
        GTEST_SKIP() << "n/a: " << o.message;
      case Status::pass:
        if (p_.expected_to_fail) {
          FAIL() << p_.id << " is a known-defective method and was expected to fail this law, but passed "
                 << o.cases << " cases: the suite no longer catches the defect";
        }
        std::cout << "  " << o.cases << " cases; " << p_.law << "\n";
        for (const auto& [tags, n] : o.tags) {
          std::cout << "    " << n << " x";
          for (const auto& t : tags) std::cout << " [" << t << "]";
          std::cout << "\n";
        }
        return;
      case Status::fail:
        if (p_.expected_to_fail) {
          std::cout << "  expected failure (known-defective method) caught:\n" << describe(o);
          return;
        }
        FAIL() << p_.law << "\ntolerance: " << p_.tolerance << "\n" << describe(o);
      case Status::gave_up:
      case Status::error:
        FAIL() << to_string(o.status) << ": " << o.message;
    }
  }

 private:
  Property p_;
  std::string suite_;
};

/// Register every property of `registry` under the gtest suite `suite`.
inline void register_gtests(const Registry& registry, const std::string& suite) {
  for (const Property& p : registry.properties()) {
    const std::string name = gtest_name(p.id);
    ::testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [p, suite]() -> ::testing::Test* { return new PropertyTest(p, suite); });
  }
}

}  // namespace orientcheck
