// orientcheck/accuracy/fit/common.hpp — the scalar types of the fits (Mp: 134-bit MPFR, L: long double).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost). The
// standard and Boost headers every part uses are included here once.
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <orient/quat.hpp>
#include <orient/scalar.hpp>

namespace orientcheck::accuracy::fit {

/// The MPFR type of every verification: 40 decimal digits = 134 bits, expression templates off
/// (docs/references/pitfalls.md: `auto` and expression templates dangle). The errors verified are ≥ 1e-12 rad,
/// so 134 bits leave ≥ 28 significant digits.
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>,
                                         boost::multiprecision::et_off>;

using L = long double;

}  // namespace orientcheck::accuracy::fit
