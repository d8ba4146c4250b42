// orientcheck/accuracy/precision.hpp — the working precision of the study's high-precision
// references: the MPFR refinements of the approximation study (methods.hpp's Mp), the MPFI
// certificates of every reported maximum (certify.hpp), and --benchmark's all-MPFR path.
//
// Configurable at build time: cmake -DORIENTCHECK_REFERENCE_DIGITS=N (decimal digits; the
// default 40 is 134 bits; Boost rounds digits up to bits). The minimum, 34 digits = 114 bits,
// keeps binary128's 113 bits: every float or double input and every product of two of them is
// then exact, which the certificates rely on (certify.hpp needs >= 106 bits). It is a CMake
// definition on the orientcheck::accuracy target, so every translation unit agrees on it (the
// types below are part of the engine's ABI). The drift study and the fits keep their own fixed
// 134 bits (drift.hpp, fit.hpp).
#pragma once

#ifndef ORIENTCHECK_REFERENCE_DIGITS
#define ORIENTCHECK_REFERENCE_DIGITS 40
#endif

namespace orientcheck::accuracy {

inline constexpr unsigned reference_digits = ORIENTCHECK_REFERENCE_DIGITS;
static_assert(reference_digits >= 34, "ORIENTCHECK_REFERENCE_DIGITS must be >= 34 (113 bits, binary128)");

}  // namespace orientcheck::accuracy
