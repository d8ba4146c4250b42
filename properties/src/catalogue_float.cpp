// The whole catalogue in float, for every backend of that scalar type (erased_backend.hpp): the
// one instantiation of the laws in float.
#include "orientcheck/catalogue.hpp"
#include "orientcheck/erased_catalogue.hpp"

orientcheck::Registry orientcheck::erased_catalogue(std::shared_ptr<const BackendTable<float>> table) {
  return catalogue<float>(std::move(table));
}
