// orientcheck/catalogue.hpp — the whole property catalogue, for one backend.
//
// Instantiated for ErasedBackend<T> only, once per scalar type, in src/catalogue_<type>.cpp
// (erased_catalogue.hpp declares those four functions): a library's adapter costs only its own
// code to compile (erased_backend.hpp).
#pragma once

#include <memory>

#include "catalogue/axis_angle_laws.hpp"
#include "catalogue/bad_input_laws.hpp"
#include "catalogue/euler_laws.hpp"
#include "catalogue/interpolation_laws.hpp"
#include "catalogue/matrix_laws.hpp"
#include "catalogue/quaternion_laws.hpp"
#include "catalogue/robustness_laws.hpp"
#include "catalogue/transform_laws.hpp"
#include "catalogue/two_vector_laws.hpp"
#include "erased_backend.hpp"
#include "registry.hpp"

namespace orientcheck {

/// Every law of the catalogue for the backend `table` (n/a entries for the capabilities it lacks).
template <class T>
Registry catalogue(std::shared_ptr<const BackendTable<T>> table) {
  using B = ErasedBackend<T>;
  Registry r;
  r.set_backend(std::move(table));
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
