// orientcheck/erased_catalogue.hpp — the catalogue, compiled once per scalar type
// (src/catalogue_<type>.cpp), for any backend given as its table (erased_backend.hpp).
// Include this, not catalogue.hpp, wherever a backend's catalogue is made.
#pragma once

#include <memory>

#include "erased_backend.hpp"
#include "registry.hpp"
#include "scalars.hpp"

namespace orientcheck {
Registry erased_catalogue(std::shared_ptr<const BackendTable<float>> table);
Registry erased_catalogue(std::shared_ptr<const BackendTable<double>> table);
Registry erased_catalogue(std::shared_ptr<const BackendTable<long double>> table);
Registry erased_catalogue(std::shared_ptr<const BackendTable<mpfr100>> table);
}  // namespace orientcheck
