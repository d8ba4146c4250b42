// orient/checked.hpp — the error type of orient's checked variants.
//
// Every operation that has a precondition (unit quaternion, orthonormal matrix, nonzero axis,
// finite input) has a plain form with a documented defined result for bad input, and a
// `*_checked` form returning Checked<V>: either the value or an Error saying what was wrong.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace orient {

/// What a checked operation rejected.
enum class Error {
  non_finite,      ///< an input component is NaN or ±Inf
  zero_norm,       ///< a vector, axis or quaternion is zero (no direction)
  not_unit,        ///< a quaternion expected to be unit is not (beyond unit_tolerance)
  not_orthogonal,  ///< a matrix expected to be a rotation is not orthonormal
  reflection,      ///< a matrix is orthonormal but has determinant −1
  singular,        ///< a matrix is (numerically) singular: no unique nearest rotation
};

inline std::string_view to_string(Error e) {
  switch (e) {
    case Error::non_finite: return "non-finite input (NaN or Inf)";
    case Error::zero_norm: return "zero vector or quaternion (no direction)";
    case Error::not_unit: return "quaternion is not unit";
    case Error::not_orthogonal: return "matrix is not orthonormal";
    case Error::reflection: return "matrix is a reflection (determinant -1)";
    case Error::singular: return "matrix is singular";
  }
  return "unknown error";
}

/// Thrown by Checked::value() when it holds an error.
struct BadAccess : std::logic_error {
  explicit BadAccess(Error e) : std::logic_error(std::string(to_string(e))), error(e) {}
  Error error;
};

/// A value or an Error (a minimal std::expected, which C++20 lacks).
template <class V>
class Checked {
 public:
  Checked(V v) : state_(std::move(v)) {}  // NOLINT: implicit by design, like std::expected
  Checked(Error e) : state_(e) {}         // NOLINT

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  const V& value() const {
    if (!has_value()) throw BadAccess(std::get<1>(state_));
    return std::get<0>(state_);
  }
  const V& operator*() const { return value(); }
  const V* operator->() const { return &value(); }
  Error error() const { return std::get<1>(state_); }

 private:
  std::variant<V, Error> state_;
};

}  // namespace orient
