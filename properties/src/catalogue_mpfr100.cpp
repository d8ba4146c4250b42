// The whole catalogue in mpfr100, for every backend of that scalar type (erased_backend.hpp): the
// one instantiation of the laws in mpfr100.
#include "orientcheck/catalogue.hpp"
#include "orientcheck/erased_catalogue.hpp"

orientcheck::Registry orientcheck::erased_catalogue(std::shared_ptr<const BackendTable<mpfr100>> table) {
  return catalogue<mpfr100>(std::move(table));
}
