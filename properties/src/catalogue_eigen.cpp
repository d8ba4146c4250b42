// The whole catalogue for Eigen 3.4 in float and double.
#include "backends/eigen.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/eigen_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::eigen_catalogue_float() { return catalogue<backends::Eigen3Backend<float>>(); }
orientcheck::Registry orientcheck::eigen_catalogue_double() { return catalogue<backends::Eigen3Backend<double>>(); }
