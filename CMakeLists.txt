cmake_minimum_required(VERSION 3.21)

# The version has one source: the C libraries' version, [workspace.package] in Cargo.toml
# (the Rust crate's own version, in [package], is another).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _sunsafepoint_manifest)
string(REGEX MATCH "\\[workspace\\.package\\][ \t\r\n]+version = \"([0-9]+\\.[0-9]+\\.[0-9]+)\""
       _sunsafepoint_version_line "${_sunsafepoint_manifest}")
set(_sunsafepoint_version "${CMAKE_MATCH_1}")

project(sunsafepoint VERSION ${_sunsafepoint_version} LANGUAGES C)

# Cargo builds the library; CMake imports what it leaves. No Corrosion: it is fetched at
# configure time.
find_program(SUNSAFEPOINT_CARGO cargo REQUIRED)
# Cargo's target directory; the test command points every build at one, so that the
# release library is built once.
set(SUNSAFEPOINT_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo" CACHE PATH
    "Cargo target directory the sunsafepoint library is built in")
set(SUNSAFEPOINT_STATIC_LIB "${SUNSAFEPOINT_CARGO_TARGET_DIR}/release/libsunsafepoint.a")
set(_sunsafepoint_cargo_shared_lib "${SUNSAFEPOINT_CARGO_TARGET_DIR}/release/libsunsafepoint.so")
# The shared library under its versioned name, next to the links the loader and the linker
# look for: libsunsafepoint.so -> libsunsafepoint.so.MAJOR (the SONAME build.rs sets) ->
# libsunsafepoint.so.MAJOR.MINOR.PATCH.
set(SUNSAFEPOINT_LIB_DIR "${CMAKE_CURRENT_BINARY_DIR}/lib")
set(SUNSAFEPOINT_SONAME "libsunsafepoint.so.${PROJECT_VERSION_MAJOR}")
set(SUNSAFEPOINT_SHARED_LIB "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so.${PROJECT_VERSION}")
set(SUNSAFEPOINT_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
file(GLOB_RECURSE _sunsafepoint_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs"
     "${CMAKE_CURRENT_SOURCE_DIR}/capi/src/*.rs" "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/src/*.rs"
     "${CMAKE_CURRENT_SOURCE_DIR}/capi/runtime/src/*.rs")

add_custom_command(
  OUTPUT "${SUNSAFEPOINT_STATIC_LIB}" "${SUNSAFEPOINT_SHARED_LIB}"
  COMMAND "${SUNSAFEPOINT_CARGO}" build --release --locked --package sunsafepoint-capi
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
          --target-dir "${SUNSAFEPOINT_CARGO_TARGET_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${SUNSAFEPOINT_LIB_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${_sunsafepoint_cargo_shared_lib}" "${SUNSAFEPOINT_SHARED_LIB}"
  COMMAND "${CMAKE_COMMAND}" -E create_symlink "libsunsafepoint.so.${PROJECT_VERSION}"
          "${SUNSAFEPOINT_LIB_DIR}/${SUNSAFEPOINT_SONAME}"
  COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SUNSAFEPOINT_SONAME}" "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so"
  DEPENDS ${_sunsafepoint_sources} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/runtime/Cargo.toml"
  COMMENT "Building the sunsafepoint Rust library with cargo"
  USES_TERMINAL)
add_custom_target(sunsafepoint_cargo_build ALL
  DEPENDS "${SUNSAFEPOINT_STATIC_LIB}" "${SUNSAFEPOINT_SHARED_LIB}")

# The static library needs no system library: it is no_std (capi/), brings its own math and
# calls only the memory routines (memcpy, memset, ...) that every C runtime has.
add_library(sunsafepoint::static STATIC IMPORTED GLOBAL)
set_target_properties(sunsafepoint::static PROPERTIES
  IMPORTED_LOCATION "${SUNSAFEPOINT_STATIC_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}")
add_dependencies(sunsafepoint::static sunsafepoint_cargo_build)

add_library(sunsafepoint::shared SHARED IMPORTED GLOBAL)
set_target_properties(sunsafepoint::shared PROPERTIES
  IMPORTED_LOCATION "${SUNSAFEPOINT_SHARED_LIB}"
  IMPORTED_SONAME "${SUNSAFEPOINT_SONAME}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}")
add_dependencies(sunsafepoint::shared sunsafepoint_cargo_build)

add_library(sunsafepoint::sunsafepoint ALIAS sunsafepoint::static)

# Installation: header, both libraries, a CMake package giving the targets above, and a
# pkg-config file. On by default only when this is the top-level project.
option(SUNSAFEPOINT_INSTALL "Install the sunsafepoint header, libraries and package files" ${PROJECT_IS_TOP_LEVEL})
if(SUNSAFEPOINT_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(SUNSAFEPOINT_CMAKE_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/sunsafepoint")
  install(FILES "${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(FILES "${SUNSAFEPOINT_STATIC_LIB}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(FILES "${SUNSAFEPOINT_SHARED_LIB}" "${SUNSAFEPOINT_LIB_DIR}/${SUNSAFEPOINT_SONAME}"
                "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so"
          DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

  configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/sunsafepointConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
    INSTALL_DESTINATION "${SUNSAFEPOINT_CMAKE_PACKAGE_DIR}"
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
          DESTINATION "${SUNSAFEPOINT_CMAKE_PACKAGE_DIR}")

  # pkg-config: paths relative to the .pc file, so the prefix may move (`--prefix`). No
  # Libs.private: the static library needs no system library.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(SUNSAFEPOINT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH _sunsafepoint_pc_up "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
    string(REGEX REPLACE "/$" "" _sunsafepoint_pc_up "${_sunsafepoint_pc_up}")
    set(SUNSAFEPOINT_PC_PREFIX "\${pcfiledir}/${_sunsafepoint_pc_up}")
  endif()
  foreach(_dir LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${_dir}}")
      set(SUNSAFEPOINT_PC_${_dir} "${CMAKE_INSTALL_${_dir}}")
    else()
      set(SUNSAFEPOINT_PC_${_dir} "\${prefix}/${CMAKE_INSTALL_${_dir}}")
    endif()
  endforeach()
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/sunsafepoint.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint.pc" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
endif()

if(PROJECT_IS_TOP_LEVEL)
  # sunsafepoint.fmu (FMI 2.0 Co-Simulation); part of `all` only where FMPy's headers are found.
  add_subdirectory(fmu)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(c_tests)
    add_subdirectory(tests/install)
  endif()
  option(SUNSAFEPOINT_BUILD_BENCHMARKS "Build the C benchmark against Basilisk (benches/run_c_bench.sh)" OFF)
  if(SUNSAFEPOINT_BUILD_BENCHMARKS)
    add_subdirectory(benches/c)
  endif()
endif()
