# A consumer of one install prefix holding several processors' installs (tests/cross/run.sh):
# the package found under this project's toolchain file, and the static library it gives.
cmake_minimum_required(VERSION 3.21)
project(sdk_consumer LANGUAGES C)
find_package(sunsafepoint 1 CONFIG REQUIRED)
get_target_property(_library sunsafepoint::static IMPORTED_LOCATION)
if(NOT EXISTS "${_library}")
  message(FATAL_ERROR "sunsafepoint::static names ${_library}, which does not exist")
endif()
message(STATUS "sdk_consumer: sunsafepoint::static is ${_library}")
