cmake_minimum_required(VERSION 3.16)

# The version has one source: Cargo.toml.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _sunsafepoint_version_line
     REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"" LIMIT_COUNT 1)
string(REGEX REPLACE "^version = \"([0-9.]+)\"" "\\1" _sunsafepoint_version "${_sunsafepoint_version_line}")

project(sunsafepoint VERSION ${_sunsafepoint_version} LANGUAGES C)

# Cargo builds the library; CMake imports what it leaves. No Corrosion: it is fetched at
# configure time.
find_program(SUNSAFEPOINT_CARGO cargo REQUIRED)
set(SUNSAFEPOINT_CARGO_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo")
set(SUNSAFEPOINT_STATIC_LIB "${SUNSAFEPOINT_CARGO_DIR}/release/libsunsafepoint.a")
set(SUNSAFEPOINT_SHARED_LIB "${SUNSAFEPOINT_CARGO_DIR}/release/libsunsafepoint.so")
set(SUNSAFEPOINT_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
file(GLOB_RECURSE _sunsafepoint_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs")

add_custom_command(
  OUTPUT "${SUNSAFEPOINT_STATIC_LIB}" "${SUNSAFEPOINT_SHARED_LIB}"
  COMMAND "${SUNSAFEPOINT_CARGO}" build --release --lib
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
          --target-dir "${SUNSAFEPOINT_CARGO_DIR}"
  DEPENDS ${_sunsafepoint_sources} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
  COMMENT "Building the sunsafepoint Rust library with cargo"
  USES_TERMINAL)
add_custom_target(sunsafepoint_cargo_build ALL
  DEPENDS "${SUNSAFEPOINT_STATIC_LIB}" "${SUNSAFEPOINT_SHARED_LIB}")

# What a Rust staticlib needs from the system (cargo's --print native-static-libs).
set(SUNSAFEPOINT_STATIC_LINK_LIBS pthread m dl rt util gcc_s c)

add_library(sunsafepoint::static STATIC IMPORTED GLOBAL)
set_target_properties(sunsafepoint::static PROPERTIES
  IMPORTED_LOCATION "${SUNSAFEPOINT_STATIC_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${SUNSAFEPOINT_STATIC_LINK_LIBS}")
add_dependencies(sunsafepoint::static sunsafepoint_cargo_build)

add_library(sunsafepoint::shared SHARED IMPORTED GLOBAL)
set_target_properties(sunsafepoint::shared PROPERTIES
  IMPORTED_LOCATION "${SUNSAFEPOINT_SHARED_LIB}"
  IMPORTED_NO_SONAME FALSE
  INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}")
add_dependencies(sunsafepoint::shared sunsafepoint_cargo_build)

add_library(sunsafepoint::sunsafepoint ALIAS sunsafepoint::static)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(c_tests)
  endif()
endif()
