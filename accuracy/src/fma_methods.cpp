// The "float+fma" twins of lib/'s interpolation methods: the method catalogue
// (methods/include/orientcheck/methods/catalogue.hpp) compiled a second time,
// in float only, with -mfma -ffp-contract=fast (accuracy/cmake/engine.cmake), into a shared
// library with hidden visibility (fma_twins.hpp says why).
#include "fma_twins.hpp"

#include <orientcheck/methods/catalogue.hpp>

namespace orientcheck::accuracy {

#if !defined(__FMA__)
#error "fma_methods.cpp must be compiled with -mfma (accuracy/cmake/engine.cmake)"
#endif

std::vector<std::pair<std::string, FloatInterp>> fma_float_methods() {
  std::vector<std::pair<std::string, FloatInterp>> out;
  methods::for_each_method([&out](const methods::MethodInfo& info, auto f) {
    out.emplace_back(info.name, FloatInterp([f](const orient::Quat<float>& p, const orient::Quat<float>& q, const float& t) {
                       return f(p, q, t);
                     }));
  });
  return out;
}

}  // namespace orientcheck::accuracy
