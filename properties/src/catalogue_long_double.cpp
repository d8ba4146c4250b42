// The whole catalogue in long double, for every backend of that scalar type (erased_backend.hpp): the
// one instantiation of the laws in long double.
#include "orientcheck/catalogue.hpp"
#include "orientcheck/erased_catalogue.hpp"

orientcheck::Registry orientcheck::erased_catalogue(std::shared_ptr<const BackendTable<long double>> table) {
  return catalogue<long double>(std::move(table));
}
