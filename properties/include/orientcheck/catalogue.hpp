// orientcheck/catalogue.hpp — the whole property catalogue, for one backend.
#pragma once

#include "catalogue/axis_angle_laws.hpp"
#include "catalogue/bad_input_laws.hpp"
#include "catalogue/euler_laws.hpp"
#include "catalogue/interpolation_laws.hpp"
#include "catalogue/matrix_laws.hpp"
#include "catalogue/quaternion_laws.hpp"
#include "catalogue/robustness_laws.hpp"
#include "catalogue/transform_laws.hpp"
#include "catalogue/two_vector_laws.hpp"
#include "registry.hpp"

namespace orientcheck {

/// Every law of the catalogue for backend B (n/a entries for the capabilities B lacks).
template <class B>
Registry catalogue() {
  Registry r;
  add_quaternion_laws<B>(r);
  add_matrix_laws<B>(r);
  add_axis_angle_laws<B>(r);
  add_euler_laws<B>(r);
  add_two_vector_laws<B>(r);
  add_transform_laws<B>(r);
  add_interpolation_laws<B>(r);
  add_bad_input_laws<B>(r);
  add_robustness_laws<B>(r);
  return r;
}

}  // namespace orientcheck
