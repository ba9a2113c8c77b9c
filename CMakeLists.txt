cmake_minimum_required(VERSION 3.21)

# A second add_subdirectory of the library in one build (two applications of one mission
# that each take it) reuses the first one's targets.
if(TARGET sunsafepoint::static)
  message(STATUS "sunsafepoint: already part of this build; reusing its targets")
  return()
endif()

# The version has one source: the C libraries' version, [workspace.package] in Cargo.toml
# (the Rust crate's own version, in [package], is another).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _sunsafepoint_manifest)
if(NOT _sunsafepoint_manifest MATCHES "\n\\[workspace\\.package\\][^[]*\nversion = \"([0-9]+\\.[0-9]+\\.[0-9]+)\"")
  message(FATAL_ERROR "no version = \"MAJOR.MINOR.PATCH\" in Cargo.toml's [workspace.package]")
endif()
set(_sunsafepoint_version "${CMAKE_MATCH_1}")
unset(_sunsafepoint_manifest)

project(sunsafepoint VERSION ${_sunsafepoint_version} LANGUAGES C)

# The toolchain, the Rust target, the artefacts' names (cmake/SunsafepointCargo.cmake).
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/SunsafepointCargo.cmake")

set(SUNSAFEPOINT_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
file(GLOB_RECURSE _sunsafepoint_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs"
     "${CMAKE_CURRENT_SOURCE_DIR}/capi/src/*.rs" "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/src/*.rs"
     "${CMAKE_CURRENT_SOURCE_DIR}/capi/runtime/src/*.rs")

# Under make, cargo takes its jobs from make's job server, so that `-j` bounds it.
set(_sunsafepoint_job_server "")
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.28)
  set(_sunsafepoint_job_server JOB_SERVER_AWARE ON)
endif()
add_custom_command(
  OUTPUT "${SUNSAFEPOINT_STATIC_LIB}" ${_sunsafepoint_shared_files} ${SUNSAFEPOINT_IMPLIB}
  COMMAND "${CMAKE_COMMAND}" -E env ${_sunsafepoint_cargo_env}
          "${SUNSAFEPOINT_CARGO}" ${_sunsafepoint_cargo_command} --profile "${SUNSAFEPOINT_CARGO_PROFILE}"
          --locked --package sunsafepoint-capi ${_sunsafepoint_cargo_target_args}
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
          --target-dir "${SUNSAFEPOINT_CARGO_TARGET_DIR}"
  ${_sunsafepoint_shared_steps}
  DEPENDS ${_sunsafepoint_sources} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
          "${CMAKE_CURRENT_SOURCE_DIR}/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/runtime/Cargo.toml"
  COMMENT "Building the sunsafepoint Rust library for ${SUNSAFEPOINT_TRIPLE} with cargo"
  VERBATIM
  USES_TERMINAL
  ${_sunsafepoint_job_server})
add_custom_target(sunsafepoint_cargo_build ALL
  DEPENDS "${SUNSAFEPOINT_STATIC_LIB}" ${_sunsafepoint_shared_files})

# The static library needs no system library: it is no_std (capi/), brings its own math and
# calls only the memory routines (memcpy, memset, ...) that every C runtime has.
add_library(sunsafepoint::static STATIC IMPORTED GLOBAL)
set_target_properties(sunsafepoint::static PROPERTIES
  IMPORTED_LOCATION "${SUNSAFEPOINT_STATIC_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}")
add_dependencies(sunsafepoint::static sunsafepoint_cargo_build)

if(SUNSAFEPOINT_SHARED_LIB)
  add_library(sunsafepoint::shared SHARED IMPORTED GLOBAL)
  set_target_properties(sunsafepoint::shared PROPERTIES
    IMPORTED_LOCATION "${SUNSAFEPOINT_SHARED_LIB}"
    INTERFACE_INCLUDE_DIRECTORIES "${SUNSAFEPOINT_INCLUDE_DIR}")
  if(SUNSAFEPOINT_SONAME)
    set_target_properties(sunsafepoint::shared PROPERTIES IMPORTED_SONAME "${SUNSAFEPOINT_SONAME}")
  endif()
  if(SUNSAFEPOINT_IMPLIB)
    set_target_properties(sunsafepoint::shared PROPERTIES IMPORTED_IMPLIB "${SUNSAFEPOINT_IMPLIB}")
  endif()
  add_dependencies(sunsafepoint::shared sunsafepoint_cargo_build)
endif()

add_library(sunsafepoint::sunsafepoint ALIAS sunsafepoint::static)

# Installation: header, the libraries, a CMake package giving the targets above, and a
# pkg-config file. On by default only when this is the top-level project.
option(SUNSAFEPOINT_INSTALL "Install the sunsafepoint header, libraries and package files" ${PROJECT_IS_TOP_LEVEL})
if(SUNSAFEPOINT_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(SUNSAFEPOINT_CMAKE_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/sunsafepoint")
  install(FILES "${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(FILES "${SUNSAFEPOINT_STATIC_LIB}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  set(_sunsafepoint_executable_permissions
      PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  if(SUNSAFEPOINT_SHARED_KIND STREQUAL "windows")
    install(FILES "${SUNSAFEPOINT_SHARED_LIB}" DESTINATION "${CMAKE_INSTALL_BINDIR}" ${_sunsafepoint_executable_permissions})
    install(FILES "${SUNSAFEPOINT_IMPLIB}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  elseif(SUNSAFEPOINT_SHARED_LIB)
    install(FILES ${_sunsafepoint_shared_files} DESTINATION "${CMAKE_INSTALL_LIBDIR}" ${_sunsafepoint_executable_permissions})
  endif()

  # The package records the processor and ABI it was built for; its find_package compares
  # them with the consumer's C compiler (cmake/SunsafepointRustTarget.cmake, installed beside).
  if(NOT _sunsafepoint_macros)
    sunsafepoint_compiler_macros(_sunsafepoint_macros _sunsafepoint_compiler_command)
    sunsafepoint_c_abi(_sunsafepoint_c "${_sunsafepoint_macros}")
  endif()
  foreach(_field ARCH FLOAT ENDIAN POINTER)
    set(SUNSAFEPOINT_PACKAGE_${_field} "${_sunsafepoint_c_${_field}}")
  endforeach()
  # The flags cargo was given (derived or SUNSAFEPOINT_RUSTFLAGS), which the code depends on.
  list(JOIN _sunsafepoint_rustflags " " SUNSAFEPOINT_PACKAGE_RUSTFLAGS)
  get_filename_component(SUNSAFEPOINT_SHARED_NAME "${SUNSAFEPOINT_SHARED_LIB}" NAME)
  get_filename_component(SUNSAFEPOINT_IMPLIB_NAME "${SUNSAFEPOINT_IMPLIB}" NAME)
  configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/sunsafepointConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
    INSTALL_DESTINATION "${SUNSAFEPOINT_CMAKE_PACKAGE_DIR}"
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR)
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
                "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SunsafepointRustTarget.cmake"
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
  # What runs on the build machine only (the FMUs, the installed package's consumers) is
  # left out of a cross build.
  if(NOT CMAKE_CROSSCOMPILING)
    # sunsafepoint.fmu (FMI 2.0) and sunsafepoint-fmi3.fmu (FMI 3.0), Co-Simulation; part of
    # `all` only where FMPy's headers are found.
    add_subdirectory(fmu)
  endif()
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(c_tests)
    if(NOT CMAKE_CROSSCOMPILING)
      add_subdirectory(tests/install)
      add_subdirectory(tests/rust_target)
    endif()
  endif()
  option(SUNSAFEPOINT_BUILD_BENCHMARKS "Build the C benchmark against Basilisk (benches/run_c_bench.sh)" OFF)
  if(SUNSAFEPOINT_BUILD_BENCHMARKS)
    add_subdirectory(benches/c)
  endif()
endif()
