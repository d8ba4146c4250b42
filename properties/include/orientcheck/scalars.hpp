// orientcheck/scalars.hpp — the multiprecision scalar types the catalogue runs in.
#pragma once

#include <boost/multiprecision/mpfr.hpp>

namespace orientcheck {

/// 100 decimal digits (about 333 bits), expression templates off: the catalogue's MPFR backend
/// scalar, the same type as lib/'s unit tests use.
using mpfr100 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<100>,
                                              boost::multiprecision::et_off>;

/// Reference values: 40 decimal digits (133 bits), far beyond long double's 64.
using Reference = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>,
                                                boost::multiprecision::et_off>;

}  // namespace orientcheck
