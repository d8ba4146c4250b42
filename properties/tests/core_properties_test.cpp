// The whole catalogue against orient's core, in float, double, long double and 100-digit MPFR
// (the same templates in every type; long double not in a build with
// ORIENTCHECK_LONG_DOUBLE_CATALOGUE=OFF, properties/CMakeLists.txt). CTest label: properties.
#include <gtest/gtest.h>

#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/gtest_runner.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_float(), "orient_float");
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_double(), "orient_double");
#if ORIENTCHECK_LONG_DOUBLE_CATALOGUE
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_long_double(), "orient_long_double");
#endif
  orientcheck::register_gtests(orientcheck::orient_core_catalogue_mpfr100(), "orient_mpfr100");
  return RUN_ALL_TESTS();
}
