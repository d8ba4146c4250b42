// The whole catalogue against orient's core, in float, double, long double and 100-digit MPFR
// (the same templates in every type). CTest label: properties.
#include <gtest/gtest.h>

#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/gtest_runner.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_float(), "orient_float");
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_double(), "orient_double");
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_long_double(), "orient_long_double");
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_mpfr100(), "orient_mpfr100");
  return RUN_ALL_TESTS();
}
