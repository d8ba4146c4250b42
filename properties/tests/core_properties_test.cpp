// The whole catalogue against orient's core, in float, double and long double; a reduced set
// of groups in 100-digit MPFR (same templates). CTest label: properties.
#include <gtest/gtest.h>

#include "backends/orient_core.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/gtest_runner.hpp"
#include "orientcheck/scalars.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  using orientcheck::backends::OrientCore;
  orientcheck::register_gtests(orientcheck::catalogue<OrientCore<float>>(), "orient_float");
  orientcheck::register_gtests(orientcheck::catalogue<OrientCore<double>>(), "orient_double");
  orientcheck::register_gtests(orientcheck::catalogue<OrientCore<long double>>(), "orient_long_double");
  orientcheck::register_gtests(orientcheck::catalogue<OrientCore<orientcheck::mpfr100>>(), "orient_mpfr100");
  return RUN_ALL_TESTS();
}
