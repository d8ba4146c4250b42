// Generators instantiated for orientcheck::mpfr100 (one file per type, so they compile in parallel).
#include "instantiate_generators.hpp"

OC_INSTANTIATE_GENERATORS(orientcheck::mpfr100)
