# A backend whose library is not installed is skipped, visibly: orientcheck_add_backend returns
# before creating any target, says so with a status line, and records it for skipped_backends()
# (the conformance report's "not built" line). Run as cmake -P (ctest backend_not_installed_is_skipped).
include("${CMAKE_CURRENT_LIST_DIR}/AddBackend.cmake")
orientcheck_add_backend(NAME nosuchlib HEADER backends/nosuchlib.hpp FIND_HEADER nosuchlib/no_such_header.h
                        BACKENDS orientcheck::backends::NoSuchBackend<float>)
orientcheck_add_backend(NAME nosuchpkg HEADER backends/nosuchpkg.hpp FOUND FALSE MISSING "the nosuchpkg test library"
                        BACKENDS orientcheck::backends::NoSuchBackend<double>)
get_property(skipped GLOBAL PROPERTY ORIENTCHECK_SKIPPED_BACKENDS)
get_property(registered GLOBAL PROPERTY ORIENTCHECK_REGISTERED_BACKENDS)
set(want "nosuchlib=header nosuchlib/no_such_header.h not found at configure time;nosuchpkg=the nosuchpkg test library not found at configure time")
if(NOT skipped STREQUAL want)
  message(FATAL_ERROR "skipped backends: '${skipped}', expected '${want}'")
endif()
if(registered)
  message(FATAL_ERROR "a backend whose library is missing was registered: ${registered}")
endif()
