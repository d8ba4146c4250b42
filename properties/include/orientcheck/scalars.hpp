// orientcheck/scalars.hpp — the multiprecision scalar types the catalogue runs in.
#pragma once

#include <boost/multiprecision/mpfr.hpp>
#include <type_traits>

namespace orientcheck {

/// 100 decimal digits (about 333 bits), expression templates off: the catalogue's MPFR backend
/// scalar, the same type as lib/'s unit tests use.
using mpfr100 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<100>,
                                              boost::multiprecision::et_off>;

/// Reference values: 40 decimal digits (134 bits), far beyond long double's 64.
using Reference = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>,
                                                boost::multiprecision::et_off>;

/// 200 decimal digits: the reference for computations whose own scalar is mpfr100.
using mpfr200 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>,
                                              boost::multiprecision::et_off>;

/// The reference scalar for checking results computed in T: Reference for the built-in types,
/// mpfr200 for mpfr100 (a reference must be much more precise than what it checks).
template <class T>
using ReferenceFor = std::conditional_t<std::is_floating_point_v<T>, Reference, mpfr200>;

}  // namespace orientcheck
