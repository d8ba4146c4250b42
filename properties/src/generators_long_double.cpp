// Generators instantiated for long double (one file per type, so they compile in parallel).
#include "instantiate_generators.hpp"

OC_INSTANTIATE_GENERATORS(long double)
