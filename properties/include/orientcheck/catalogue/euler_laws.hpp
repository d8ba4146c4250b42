// orientcheck/catalogue/euler_laws.hpp — (being written)
#pragma once

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {

template <class B>
void add_euler_laws(Registry& r) {
  (void)r;
}

}  // namespace orientcheck
