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

# Under make, cargo takes its jobs from make's job server, so that `-j` bounds it. Where
# CMake cannot hand the job server on (before 3.28, or another generator), cargo gets none
# to look for: make's MAKEFLAGS would name descriptors it does not inherit.
set(_sunsafepoint_job_server "")
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.28 AND CMAKE_GENERATOR MATCHES "Makefiles")
  set(_sunsafepoint_job_server JOB_SERVER_AWARE ON)
else()
  list(APPEND _sunsafepoint_cargo_env --unset=MAKEFLAGS --unset=MFLAGS --unset=CARGO_MAKEFLAGS)
endif()
# A cross build's library is checked against the C compiler's object before anything links
# it (cmake/SunsafepointRustTarget.cmake, sunsafepoint_check_library).
# The verdict is a file of the build (sunsafepoint_objects_checked.txt), an output of the
# step: a failed check leaves none, so the next build checks again.
set(_sunsafepoint_check_steps "")
set(_sunsafepoint_check_stamp "")
if(SUNSAFEPOINT_PROBE_OBJECT)
  set(_sunsafepoint_check_stamp "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint_objects_checked.txt")
  set(_sunsafepoint_check_steps
    COMMAND "${CMAKE_COMMAND}" "-DREADELF=${CMAKE_READELF}" "-DLIBRARY=${SUNSAFEPOINT_STATIC_LIB}"
            "-DPROBE=${SUNSAFEPOINT_PROBE_OBJECT}" "-DSTAMP=${_sunsafepoint_check_stamp}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SunsafepointCheckObjects.cmake")
endif()
add_custom_command(
  OUTPUT "${SUNSAFEPOINT_STATIC_LIB}" ${_sunsafepoint_shared_files} ${SUNSAFEPOINT_IMPLIB} ${_sunsafepoint_check_stamp}
  COMMAND "${CMAKE_COMMAND}" -E env ${_sunsafepoint_cargo_env}
          "${SUNSAFEPOINT_CARGO}" ${_sunsafepoint_cargo_command} --profile "${SUNSAFEPOINT_CARGO_PROFILE}"
          --locked --package sunsafepoint-capi ${_sunsafepoint_cargo_target_args}
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
          --target-dir "${SUNSAFEPOINT_CARGO_TARGET_DIR}"
  ${_sunsafepoint_check_steps}
  ${_sunsafepoint_shared_steps}
  DEPENDS ${_sunsafepoint_sources} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
          "${CMAKE_CURRENT_SOURCE_DIR}/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/capi/ffi/build.rs"
          "${CMAKE_CURRENT_SOURCE_DIR}/capi/runtime/Cargo.toml"
          "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SunsafepointRustTarget.cmake"
  COMMENT "Building the sunsafepoint Rust library for ${SUNSAFEPOINT_TRIPLE} with cargo"
  VERBATIM
  USES_TERMINAL
  ${_sunsafepoint_job_server})
add_custom_target(sunsafepoint_cargo_build ALL
  DEPENDS "${SUNSAFEPOINT_STATIC_LIB}" ${_sunsafepoint_shared_files} ${_sunsafepoint_check_stamp})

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

  # The package records what the C compiler says of the processor, ABI and instruction set
  # (sunsafepoint_c_identity, not the Rust target or flags cargo was given), in a file of
  # its own beside sunsafepointConfig.cmake, whose find_package takes the install that
  # matches the consumer's compiler. A cross build's libraries go to a directory named by
  # that identity, so that the installs of several toolchain files share one prefix.
  if(NOT _sunsafepoint_macros)
    sunsafepoint_compiler_macros(_sunsafepoint_macros _sunsafepoint_compiler_command)
  endif()
  if(NOT DEFINED _sunsafepoint_probe_ELF)
    sunsafepoint_compiler_probe(_sunsafepoint_probe_object)
    set(_sunsafepoint_probe_ELF FALSE)
    if(_sunsafepoint_probe_object)
      find_program(CMAKE_READELF NAMES readelf llvm-readelf)
      sunsafepoint_object_attributes(_sunsafepoint_probe "${CMAKE_READELF}" "${_sunsafepoint_probe_object}")
    endif()
  endif()
  sunsafepoint_c_identity(_sunsafepoint_identity "${_sunsafepoint_macros}" _sunsafepoint_probe)
  set(_sunsafepoint_identity_text "")
  foreach(_field IN LISTS _sunsafepoint_identity_FIELDS)
    string(APPEND _sunsafepoint_identity_text "${_field}=${_sunsafepoint_identity_${_field}}\n")
  endforeach()
  string(SHA256 _sunsafepoint_identity_hash "${_sunsafepoint_identity_text}")
  string(SUBSTRING "${_sunsafepoint_identity_hash}" 0 8 _sunsafepoint_identity_hash)
  set(SUNSAFEPOINT_INSTALL_ID "${SUNSAFEPOINT_TRIPLE}-${_sunsafepoint_identity_hash}")
  if(CMAKE_CROSSCOMPILING OR SUNSAFEPOINT_RUST_TARGET)
    set(_sunsafepoint_install_libdir "${CMAKE_INSTALL_LIBDIR}/sunsafepoint/${SUNSAFEPOINT_INSTALL_ID}")
    set(_sunsafepoint_install_bindir "${CMAKE_INSTALL_BINDIR}/sunsafepoint/${SUNSAFEPOINT_INSTALL_ID}")
  else()
    set(_sunsafepoint_install_libdir "${CMAKE_INSTALL_LIBDIR}")
    set(_sunsafepoint_install_bindir "${CMAKE_INSTALL_BINDIR}")
  endif()
  install(FILES "${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(FILES "${SUNSAFEPOINT_STATIC_LIB}" DESTINATION "${_sunsafepoint_install_libdir}")
  set(_sunsafepoint_executable_permissions
      PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  if(SUNSAFEPOINT_SHARED_KIND STREQUAL "windows")
    install(FILES "${SUNSAFEPOINT_SHARED_LIB}" DESTINATION "${_sunsafepoint_install_bindir}" ${_sunsafepoint_executable_permissions})
    install(FILES "${SUNSAFEPOINT_IMPLIB}" DESTINATION "${_sunsafepoint_install_libdir}")
  elseif(SUNSAFEPOINT_SHARED_LIB)
    install(FILES ${_sunsafepoint_shared_files} DESTINATION "${_sunsafepoint_install_libdir}" ${_sunsafepoint_executable_permissions})
  endif()

  get_filename_component(_sunsafepoint_static_name "${SUNSAFEPOINT_STATIC_LIB}" NAME)
  get_filename_component(_sunsafepoint_shared_name "${SUNSAFEPOINT_SHARED_LIB}" NAME)
  get_filename_component(_sunsafepoint_implib_name "${SUNSAFEPOINT_IMPLIB}" NAME)
  list(JOIN _sunsafepoint_rustflags " " _sunsafepoint_rustflags_text)
  string(REGEX REPLACE " -x c -dM -E -$" "" _sunsafepoint_built_under "${_sunsafepoint_compiler_command}")
  set(_sunsafepoint_descriptor "# sunsafepoint ${PROJECT_VERSION} for ${SUNSAFEPOINT_TRIPLE}, included by sunsafepointConfig.cmake.\n")
  foreach(_pair "ID|${SUNSAFEPOINT_INSTALL_ID}" "TRIPLE|${SUNSAFEPOINT_TRIPLE}" "RUSTFLAGS_GIVEN|${_sunsafepoint_rustflags_text}"
      "MATH_VARIANT|${SUNSAFEPOINT_MATH_VARIANT}"
      "BUILT_UNDER|${_sunsafepoint_built_under}" "LIBDIR|${_sunsafepoint_install_libdir}" "BINDIR|${_sunsafepoint_install_bindir}"
      "STATIC_NAME|${_sunsafepoint_static_name}" "SHARED_KIND|${SUNSAFEPOINT_SHARED_KIND}" "SHARED_NAME|${_sunsafepoint_shared_name}"
      "IMPLIB_NAME|${_sunsafepoint_implib_name}" "SONAME|${SUNSAFEPOINT_SONAME}" "FIELDS|${_sunsafepoint_identity_FIELDS}")
    string(FIND "${_pair}" "|" _at)
    string(SUBSTRING "${_pair}" 0 ${_at} _key)
    math(EXPR _at "${_at} + 1")
    string(SUBSTRING "${_pair}" ${_at} -1 _value)
    string(APPEND _sunsafepoint_descriptor "set(_sunsafepoint_found_${_key} \"${_value}\")\n")
  endforeach()
  foreach(_field IN LISTS _sunsafepoint_identity_FIELDS)
    string(APPEND _sunsafepoint_descriptor "set(_sunsafepoint_found_${_field} \"${_sunsafepoint_identity_${_field}}\")\n")
  endforeach()
  set(_sunsafepoint_descriptor_file "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint-${SUNSAFEPOINT_INSTALL_ID}.cmake")
  file(WRITE "${_sunsafepoint_descriptor_file}" "${_sunsafepoint_descriptor}")
  configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/sunsafepointConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
    INSTALL_DESTINATION "${SUNSAFEPOINT_CMAKE_PACKAGE_DIR}"
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
  # Architecture-independent: the installs of other processors share it, and the package
  # itself tells a consumer of another pointer width what it was built for.
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/sunsafepointConfigVersion.cmake"
                "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SunsafepointRustTarget.cmake"
                "${_sunsafepoint_descriptor_file}"
          DESTINATION "${SUNSAFEPOINT_CMAKE_PACKAGE_DIR}")

  # pkg-config: paths relative to the .pc file, so the prefix may move (`--prefix`). No
  # Libs.private: the static library needs no system library.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(SUNSAFEPOINT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH _sunsafepoint_pc_up "/${_sunsafepoint_install_libdir}/pkgconfig" "/")
    string(REGEX REPLACE "/$" "" _sunsafepoint_pc_up "${_sunsafepoint_pc_up}")
    set(SUNSAFEPOINT_PC_PREFIX "\${pcfiledir}/${_sunsafepoint_pc_up}")
  endif()
  set(_sunsafepoint_pc_LIBDIR "${_sunsafepoint_install_libdir}")
  set(_sunsafepoint_pc_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  foreach(_dir LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${_sunsafepoint_pc_${_dir}}")
      set(SUNSAFEPOINT_PC_${_dir} "${_sunsafepoint_pc_${_dir}}")
    else()
      set(SUNSAFEPOINT_PC_${_dir} "\${prefix}/${_sunsafepoint_pc_${_dir}}")
    endif()
  endforeach()
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/sunsafepoint.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint.pc" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint.pc" DESTINATION "${_sunsafepoint_install_libdir}/pkgconfig")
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
