# A downstream project using sunsafepoint the two CMake ways, built by the tests in
# tests/install:
#   -DSUNSAFEPOINT_CONSUMER_MODE=find_package      with the install prefix on CMAKE_PREFIX_PATH
#   -DSUNSAFEPOINT_CONSUMER_MODE=add_subdirectory  with -DSUNSAFEPOINT_SOURCE_DIR=<checkout>
# SUNSAFEPOINT_EXPECTED_VERSION is the version the package must report.
cmake_minimum_required(VERSION 3.16)
project(sunsafepoint_consumer LANGUAGES C)

set(SUNSAFEPOINT_CONSUMER_MODE "find_package" CACHE STRING "find_package or add_subdirectory")
set(SUNSAFEPOINT_EXPECTED_VERSION "" CACHE STRING "MAJOR.MINOR.PATCH the package must report")
set(SUNSAFEPOINT_REQUESTED_VERSION "" CACHE STRING "version to ask find_package for (default: the expected one)")

# The consumer has tests of its own; sunsafepoint must not add any to them.
include(CTest)

if(SUNSAFEPOINT_CONSUMER_MODE STREQUAL "find_package")
  if(SUNSAFEPOINT_REQUESTED_VERSION STREQUAL "")
    set(SUNSAFEPOINT_REQUESTED_VERSION "${SUNSAFEPOINT_EXPECTED_VERSION}")
  endif()
  find_package(sunsafepoint ${SUNSAFEPOINT_REQUESTED_VERSION} CONFIG REQUIRED)
  if(NOT sunsafepoint_VERSION STREQUAL SUNSAFEPOINT_EXPECTED_VERSION)
    message(FATAL_ERROR "found sunsafepoint ${sunsafepoint_VERSION}, want ${SUNSAFEPOINT_EXPECTED_VERSION}")
  endif()
elseif(SUNSAFEPOINT_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory("${SUNSAFEPOINT_SOURCE_DIR}" sunsafepoint)
else()
  message(FATAL_ERROR "unknown SUNSAFEPOINT_CONSUMER_MODE '${SUNSAFEPOINT_CONSUMER_MODE}'")
endif()

# The static library needs no system library: the target must not add any to the link.
get_target_property(_static_link_libraries sunsafepoint::static INTERFACE_LINK_LIBRARIES)
if(_static_link_libraries)
  message(FATAL_ERROR "sunsafepoint::static links ${_static_link_libraries}, but the library needs nothing")
endif()

foreach(kind sunsafepoint static shared)
  if(NOT TARGET sunsafepoint::${kind})
    message(FATAL_ERROR "sunsafepoint::${kind} is not defined")
  endif()
  add_executable(consumer_${kind} consumer.c)
  target_link_libraries(consumer_${kind} PRIVATE sunsafepoint::${kind} m)
  target_compile_definitions(consumer_${kind} PRIVATE "EXPECTED_VERSION_STRING=\"${SUNSAFEPOINT_EXPECTED_VERSION}\"")
  set_target_properties(consumer_${kind} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(consumer_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  add_test(NAME consumer.${kind} COMMAND consumer_${kind})
endforeach()
