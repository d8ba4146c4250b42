// orientcheck/backend_list.hpp — every third-party backend built into this binary, at every
// precision it has (generated from ORIENTCHECK_BACKENDS by properties/CMakeLists.txt).
#pragma once

#include <vector>

#include "backend_catalogue.hpp"

namespace orientcheck {
std::vector<BackendCatalogue> third_party_catalogues();
}  // namespace orientcheck
