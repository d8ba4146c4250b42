// accuracy/src/fma_methods.hpp — attaching the FMA twins (fma_twins.hpp) to the registry.
#pragma once

#include <vector>

#include "orientcheck/accuracy/methods.hpp"

namespace orientcheck::accuracy {

/// Sets Method::in_float_fma of every method of the catalogue when the CPU has FMA; leaves it
/// empty otherwise (fma_supported() is then false and "float+fma" is not measured).
void attach_fma_twins(std::vector<Method>& registry);

}  // namespace orientcheck::accuracy
