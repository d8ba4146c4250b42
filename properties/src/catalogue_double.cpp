// The whole catalogue in double, for every backend of that scalar type (erased_backend.hpp): the
// one instantiation of the laws in double.
#include "orientcheck/catalogue.hpp"
#include "orientcheck/erased_catalogue.hpp"

orientcheck::Registry orientcheck::erased_catalogue(std::shared_ptr<const BackendTable<double>> table) {
  return catalogue<double>(std::move(table));
}
