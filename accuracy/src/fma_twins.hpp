// accuracy/src/fma_twins.hpp — the interface of the FMA twins library (fma_methods.cpp).
//
// orient is header-only, so orient::nlerp<float> compiled with and without FMA contraction would
// be two definitions of one inline function: the linker keeps one of them and the "FMA build"
// silently becomes the plain one (or the plain one becomes FMA). The twins therefore live in a
// shared library of their own, compiled with -mfma -ffp-contract=fast and hidden visibility: its
// instantiations of orient are bound inside it, and only the function below is exported. It
// uses AVX2/FMA instructions (even to build the returned vector): call it only when
// __builtin_cpu_supports("fma") is true.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <orient/quat.hpp>

namespace orientcheck::accuracy {

using FloatInterp = std::function<orient::Quat<float>(const orient::Quat<float>&, const orient::Quat<float>&, const float&)>;

/// Every method of the method catalogue in float, compiled with FMA contraction: (name, function).
__attribute__((visibility("default"))) std::vector<std::pair<std::string, FloatInterp>> fma_float_methods();

}  // namespace orientcheck::accuracy
