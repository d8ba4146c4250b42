// cli/rapidcheck_configuration.hpp — loading RapidCheck's global configuration (RC_PARAMS) once,
// before any property runs, for the commands that run the catalogue (conformance, gate).
#pragma once

#include <rapidcheck.h>

#include <exception>
#include <iostream>
#include <sstream>
#include <string>

namespace orientcheck::cli {

/// Load RapidCheck's configuration. Loading it prints "Using configuration: seed=..." on stderr,
/// a seed these commands do not use (they run every property at their own seed), so that line is
/// swallowed; an invalid RC_PARAMS is an error of its own. Returns the error message, "" when
/// RC_PARAMS is fine (or unset).
inline std::string load_rapidcheck_configuration_quietly() {
  if (const char* env = std::getenv("RC_PARAMS")) {
    try {
      (void)rc::detail::configFromString(env);
    } catch (const std::exception& e) {
      return std::string("RC_PARAMS=\"") + env + "\" is not a valid RapidCheck configuration: " + e.what();
    }
  }
  std::ostringstream swallowed;
  std::streambuf* const old = std::cerr.rdbuf(swallowed.rdbuf());
  try {
    (void)rc::detail::configuration();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return "";
}

}  // namespace orientcheck::cli
