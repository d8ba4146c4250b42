// orientcheck/grading.hpp — the grading vocabulary of a traced library call: how far a
// library's answer is from orient's Reference-precision answer, in words (ErrorKind) and by the
// thresholds that separate the words (agrees_ulps, wrong_threshold). The conformance report
// ranks findings by it; trace.hpp records entries graded with it; traced.hpp grades.
#pragma once

namespace orientcheck {

/// How far a library's answer is from orient's Reference-precision answer, in words.
/// Ordered by severity (the conformance report ranks findings by it).
enum class ErrorKind {
  agrees = 0,          // within 4 ε of the reference: as good as a correctly rounded result
  lost_precision = 1,  // more than 4 ε, less than the thresholds below
  wrong_branch = 2,    // Euler angles that represent the right rotation, outside the promised ranges / another branch
  wrong_rotation = 3,  // a rotation (or vector) off by more than 1e-3 rad (relative)
  garbage = 4,         // a quaternion off unit by more than 1e-3, a wrong value (relative error > 1e-3) of an algebraic result
  not_finite = 5,      // NaN or Inf where the reference is finite
};

inline const char* to_string(ErrorKind k) {
  switch (k) {
    case ErrorKind::agrees: return "agrees";
    case ErrorKind::lost_precision: return "lost precision";
    case ErrorKind::wrong_branch: return "wrong branch";
    case ErrorKind::wrong_rotation: return "wrong rotation";
    case ErrorKind::garbage: return "garbage";
    case ErrorKind::not_finite: return "NaN/Inf";
  }
  return "?";
}

/// Thresholds of the kinds. 4 ε: a handful of correctly rounded operations; a library that is
/// within it on every call of a failed law has not been shown to be wrong there (the finding is
/// then "not attributed"). 1e-3 (radians, or relative): 0.057°, or a 0.1 % scale change of every
/// rotated vector — far above rounding in float (ε = 1.2e-7) and visible on screen; below it an
/// error is "lost precision", above it the result is a different rotation / a wrong value.
inline constexpr double agrees_ulps = 4;
inline constexpr double wrong_threshold = 1e-3;

}  // namespace orientcheck
