// Explicit instantiations of every generator for one scalar type (see src/generators_*.cpp).
#pragma once

#include "orientcheck/generators_impl.hpp"
#include "orientcheck/scalars.hpp"

#define OC_INSTANTIATE_GENERATORS(T)                                                         \
  template rc::Gen<T> orientcheck::gen::any_finite<T>();                                     \
  template rc::Gen<T> orientcheck::gen::unit_real<T>();                                      \
  template rc::Gen<T> orientcheck::gen::real_in<T>(T, T);                                    \
  template rc::Gen<T> orientcheck::gen::log_uniform<T>(int, int);                            \
  template rc::Gen<T> orientcheck::gen::tiny_angle<T>();                                     \
  template rc::Gen<T> orientcheck::gen::non_finite<T>();                                     \
  template rc::Gen<orient::Vec3<T>> orientcheck::gen::uniform_direction<T>();                \
  template rc::Gen<orient::Vec3<T>> orientcheck::gen::exact_axis<T>();                       \
  template rc::Gen<orient::Vec3<T>> orientcheck::gen::axis<T>();                             \
  template rc::Gen<orient::Vec3<T>> orientcheck::gen::vector<T>();                           \
  template rc::Gen<orient::Vec3<T>> orientcheck::gen::zero_or_non_finite_vector<T>();        \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::uniform_rotation<T>();                 \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::near_identity_rotation<T>();           \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::near_pi_rotation<T>();                 \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::exact_axis_rotation<T>();              \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::rotation<T>();                         \
  template rc::Gen<std::pair<orient::Quat<T>, orient::Quat<T>>> orientcheck::gen::rotation_pair<T>(); \
  template rc::Gen<orient::Quat<T>> orientcheck::gen::non_unit_quaternion<T>();              \
  template rc::Gen<orient::Mat3<T>> orientcheck::gen::near_rotation_matrix<T>();             \
  template rc::Gen<std::pair<orient::Vec3<T>, orient::Vec3<T>>> orientcheck::gen::vector_pair<T>();

