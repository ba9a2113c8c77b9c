# Included by the root CMakeLists.txt: how cargo is run for this build. Cargo builds the
# library; CMake imports what it leaves. No Corrosion: it is fetched at configure time.
#
# Sets, besides the cache settings it reads (docs/integration.md, "In your cross build"):
#   SUNSAFEPOINT_CARGO, SUNSAFEPOINT_RUSTC  the toolchain (rustc: the one beside cargo)
#   SUNSAFEPOINT_TRIPLE                     the Rust target (the host's in a native build)
#   SUNSAFEPOINT_STATIC_LIB                 the static library cargo leaves
#   SUNSAFEPOINT_SHARED_LIB                 the shared library as linked against (empty on
#                                           bare metal), SUNSAFEPOINT_SONAME (ELF) and
#                                           SUNSAFEPOINT_IMPLIB (Windows) with it
#   SUNSAFEPOINT_SHARED_KIND                elf, windows, apple or none
#   SUNSAFEPOINT_LIB_DIR                    where the ELF shared library and its links go
# and, for the cargo step, _sunsafepoint_cargo_env (`cmake -E env` arguments),
# _sunsafepoint_cargo_command, _sunsafepoint_cargo_target_args, _sunsafepoint_shared_steps
# and _sunsafepoint_shared_files.
include("${CMAKE_CURRENT_LIST_DIR}/SunsafepointRustTarget.cmake")

sunsafepoint_setting(SUNSAFEPOINT_CARGO FILEPATH "The cargo that builds the sunsafepoint library (its rustc is the one beside it)")
find_program(SUNSAFEPOINT_CARGO cargo REQUIRED)
get_filename_component(_sunsafepoint_cargo_dir "${SUNSAFEPOINT_CARGO}" DIRECTORY)
set(SUNSAFEPOINT_RUSTC "${_sunsafepoint_cargo_dir}/rustc${CMAKE_HOST_EXECUTABLE_SUFFIX}")
if(NOT EXISTS "${SUNSAFEPOINT_RUSTC}")
  message(FATAL_ERROR "sunsafepoint: no rustc beside ${SUNSAFEPOINT_CARGO} (SUNSAFEPOINT_CARGO)")
endif()
execute_process(COMMAND "${SUNSAFEPOINT_CARGO}" --version OUTPUT_VARIABLE _sunsafepoint_cargo_version
                OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND "${SUNSAFEPOINT_RUSTC}" -vV OUTPUT_VARIABLE _sunsafepoint_rustc_info)
string(REGEX MATCH "^[^\n]*" _sunsafepoint_rustc_version "${_sunsafepoint_rustc_info}")
string(REGEX MATCH "\nhost: ([^\n]*)" _ "${_sunsafepoint_rustc_info}")
set(_sunsafepoint_rustc_host "${CMAKE_MATCH_1}")
message(STATUS "sunsafepoint: cargo ${SUNSAFEPOINT_CARGO} (${_sunsafepoint_cargo_version})")
message(STATUS "sunsafepoint: rustc ${SUNSAFEPOINT_RUSTC} (${_sunsafepoint_rustc_version})")

# The Rust target: the host's in a native build (no --target), else the one the C compiler's
# ABI calls for.
sunsafepoint_setting(SUNSAFEPOINT_RUST_TARGET STRING "Rust target triple of a cross build (empty: derived from the C compiler)" "")
sunsafepoint_setting(SUNSAFEPOINT_RUSTFLAGS STRING "Codegen flags for SUNSAFEPOINT_RUST_TARGET (empty: derived with it)" "")
set(_sunsafepoint_cargo_env "")
set(_sunsafepoint_cargo_target_args "")
set(_sunsafepoint_build_std FALSE)
if(CMAKE_CROSSCOMPILING OR SUNSAFEPOINT_RUST_TARGET)
  sunsafepoint_compiler_macros(_sunsafepoint_macros _sunsafepoint_compiler_command)
  sunsafepoint_c_abi(_sunsafepoint_c "${_sunsafepoint_macros}")
  if(SUNSAFEPOINT_RUST_TARGET)
    set(SUNSAFEPOINT_TRIPLE "${SUNSAFEPOINT_RUST_TARGET}")
    set(_sunsafepoint_triple_why "given (SUNSAFEPOINT_RUST_TARGET)")
  else()
    sunsafepoint_rust_triple(SUNSAFEPOINT_TRIPLE "${_sunsafepoint_c_ARCH}" "${_sunsafepoint_c_FLOAT}" "${CMAKE_SYSTEM_NAME}")
    if(NOT SUNSAFEPOINT_TRIPLE)
      message(FATAL_ERROR "sunsafepoint: cannot tell the Rust target for this C compiler "
        "(${_sunsafepoint_compiler_command}: ${_sunsafepoint_c_WHY}; CMAKE_SYSTEM_NAME "
        "${CMAKE_SYSTEM_NAME}). Name it with -DSUNSAFEPOINT_RUST_TARGET=<triple> or the "
        "environment variable SUNSAFEPOINT_RUST_TARGET (and SUNSAFEPOINT_RUSTFLAGS for "
        "codegen flags such as -C target-cpu=...).")
    endif()
    set(_sunsafepoint_triple_why "derived from ${_sunsafepoint_c_WHY}; CMAKE_SYSTEM_NAME ${CMAKE_SYSTEM_NAME}")
  endif()
  if(SUNSAFEPOINT_RUSTFLAGS)
    separate_arguments(_sunsafepoint_rustflags NATIVE_COMMAND "${SUNSAFEPOINT_RUSTFLAGS}")
    set(_sunsafepoint_rustflags_why "given (SUNSAFEPOINT_RUSTFLAGS)")
  elseif(SUNSAFEPOINT_RUST_TARGET)
    set(_sunsafepoint_rustflags "")
    set(_sunsafepoint_rustflags_why "none given (SUNSAFEPOINT_RUSTFLAGS)")
  else()
    set(_sunsafepoint_rustflags ${_sunsafepoint_c_RUSTFLAGS})
    set(_sunsafepoint_rustflags_why "derived with the target")
  endif()
  sunsafepoint_check_rust_target("${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}" _sunsafepoint_c
    "${_sunsafepoint_compiler_command}")
  message(STATUS "sunsafepoint: C compiler: ${_sunsafepoint_compiler_command}")
  message(STATUS "sunsafepoint: Rust target ${SUNSAFEPOINT_TRIPLE}, ${_sunsafepoint_triple_why}")
  list(JOIN _sunsafepoint_rustflags " " _sunsafepoint_rustflags_text)
  if(NOT _sunsafepoint_rustflags_text)
    set(_sunsafepoint_rustflags_text "(none)")
  endif()
  message(STATUS "sunsafepoint: Rust flags ${_sunsafepoint_rustflags_text}, ${_sunsafepoint_rustflags_why}")
  sunsafepoint_core_source(_sunsafepoint_build_std _sunsafepoint_core_why "${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}")
  message(STATUS "sunsafepoint: core for ${SUNSAFEPOINT_TRIPLE}: ${_sunsafepoint_core_why}")

  # Cargo's per-target settings; RUSTFLAGS in the environment would override them.
  string(TOUPPER "${SUNSAFEPOINT_TRIPLE}" _sunsafepoint_triple_var)
  string(REGEX REPLACE "[-.]" "_" _sunsafepoint_triple_var "${_sunsafepoint_triple_var}")
  list(APPEND _sunsafepoint_cargo_env --unset=RUSTFLAGS --unset=CARGO_ENCODED_RUSTFLAGS)
  if(_sunsafepoint_rustflags)
    list(JOIN _sunsafepoint_rustflags " " _sunsafepoint_joined)
    list(APPEND _sunsafepoint_cargo_env "CARGO_TARGET_${_sunsafepoint_triple_var}_RUSTFLAGS=${_sunsafepoint_joined}")
  endif()
  list(APPEND _sunsafepoint_cargo_target_args --target "${SUNSAFEPOINT_TRIPLE}")
  if(_sunsafepoint_build_std)
    list(APPEND _sunsafepoint_cargo_env RUSTC_BOOTSTRAP=1)
    list(APPEND _sunsafepoint_cargo_target_args -Zbuild-std=core)
  endif()
  set(_sunsafepoint_linker_var "CARGO_TARGET_${_sunsafepoint_triple_var}_LINKER")
else()
  set(SUNSAFEPOINT_TRIPLE "${_sunsafepoint_rustc_host}")
  message(STATUS "sunsafepoint: Rust target: the host's, ${SUNSAFEPOINT_TRIPLE}")
endif()
list(APPEND _sunsafepoint_cargo_env "RUSTC=${SUNSAFEPOINT_RUSTC}")

# How the core takes square roots and exact products (build.rs): the processor's instructions
# where the target has them and the compiler lets `core` reach them (auto), always (on: the
# build then runs the compiler with RUSTC_BOOTSTRAP=1), or never (off). Every choice gives the
# same bits; only instruction counts differ.
sunsafepoint_setting(SUNSAFEPOINT_HARDWARE_MATH STRING "Hardware square root and FMA in the library: auto, on or off" auto)
set_property(CACHE SUNSAFEPOINT_HARDWARE_MATH PROPERTY STRINGS auto on off)
if(NOT SUNSAFEPOINT_HARDWARE_MATH MATCHES "^(auto|on|off)$")
  message(FATAL_ERROR "SUNSAFEPOINT_HARDWARE_MATH is '${SUNSAFEPOINT_HARDWARE_MATH}'; want auto, on or off")
endif()
# (auto is build.rs's default: not passed, so that a plain `cargo build` of the same target
# directory does not rerun build.rs.)
if(NOT SUNSAFEPOINT_HARDWARE_MATH STREQUAL "auto")
  list(APPEND _sunsafepoint_cargo_env "SUNSAFEPOINT_HARDWARE_MATH=${SUNSAFEPOINT_HARDWARE_MATH}")
endif()
if(SUNSAFEPOINT_HARDWARE_MATH STREQUAL "on")
  list(APPEND _sunsafepoint_cargo_env RUSTC_BOOTSTRAP=1)
  set(_sunsafepoint_math_why "the processor's instructions wherever the target has them (RUSTC_BOOTSTRAP=1)")
elseif(SUNSAFEPOINT_HARDWARE_MATH STREQUAL "off")
  set(_sunsafepoint_math_why "the libm crate's square root and Dekker's product, never the instructions")
elseif(_sunsafepoint_build_std OR "$ENV{RUSTC_BOOTSTRAP}" STREQUAL "1" OR _sunsafepoint_rustc_version MATCHES "nightly")
  set(_sunsafepoint_math_why "the processor's instructions where the target has them (this compiler reaches core::f64::math)")
else()
  set(_sunsafepoint_math_why "the processor's instructions where the target has them, if the compiler reaches core::f64::math (a stable one without RUSTC_BOOTSTRAP does not)")
endif()
message(STATUS "sunsafepoint: hardware square root/FMA: ${SUNSAFEPOINT_HARDWARE_MATH} (SUNSAFEPOINT_HARDWARE_MATH): "
  "${_sunsafepoint_math_why}; `cargo build -vv` shows build.rs's choice")

# Cargo's target directory; the test command points every native build at one, so that the
# release library is built once.
set(SUNSAFEPOINT_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo" CACHE PATH
    "Cargo target directory the sunsafepoint library is built in")
set(SUNSAFEPOINT_CARGO_PROFILE release CACHE STRING "Cargo profile the sunsafepoint library is built with")
if(SUNSAFEPOINT_CARGO_PROFILE STREQUAL "dev")
  set(_sunsafepoint_profile_dir debug)
else()
  set(_sunsafepoint_profile_dir "${SUNSAFEPOINT_CARGO_PROFILE}")
endif()
if(_sunsafepoint_cargo_target_args)
  set(_sunsafepoint_artefacts "${SUNSAFEPOINT_CARGO_TARGET_DIR}/${SUNSAFEPOINT_TRIPLE}/${_sunsafepoint_profile_dir}")
else()
  set(_sunsafepoint_artefacts "${SUNSAFEPOINT_CARGO_TARGET_DIR}/${_sunsafepoint_profile_dir}")
endif()

# What the target's linker calls the libraries. Bare metal has no shared library: cargo then
# builds the static one only.
set(SUNSAFEPOINT_STATIC_NAME libsunsafepoint.a)
set(SUNSAFEPOINT_SHARED_KIND elf)
set(SUNSAFEPOINT_SONAME "")
set(SUNSAFEPOINT_IMPLIB "")
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" OR SUNSAFEPOINT_TRIPLE MATCHES "-none(-|$)")
  set(SUNSAFEPOINT_SHARED_KIND none)
elseif(SUNSAFEPOINT_TRIPLE MATCHES "-windows-gnu")
  set(SUNSAFEPOINT_SHARED_KIND windows)
  set(_sunsafepoint_shared_name sunsafepoint.dll)
  set(_sunsafepoint_implib_name libsunsafepoint.dll.a)
elseif(SUNSAFEPOINT_TRIPLE MATCHES "-windows-msvc")
  set(SUNSAFEPOINT_SHARED_KIND windows)
  set(SUNSAFEPOINT_STATIC_NAME sunsafepoint.lib)
  set(_sunsafepoint_shared_name sunsafepoint.dll)
  set(_sunsafepoint_implib_name sunsafepoint.dll.lib)
elseif(SUNSAFEPOINT_TRIPLE MATCHES "-apple-")
  set(SUNSAFEPOINT_SHARED_KIND apple)
  set(_sunsafepoint_shared_name libsunsafepoint.dylib)
endif()
set(SUNSAFEPOINT_STATIC_LIB "${_sunsafepoint_artefacts}/${SUNSAFEPOINT_STATIC_NAME}")
set(SUNSAFEPOINT_LIB_DIR "${CMAKE_CURRENT_BINARY_DIR}/lib")
set(_sunsafepoint_shared_steps "")
if(SUNSAFEPOINT_SHARED_KIND STREQUAL "elf")
  # The shared library under its versioned name, next to the links the loader and the linker
  # look for: libsunsafepoint.so -> libsunsafepoint.so.MAJOR (the SONAME capi/build.rs sets)
  # -> libsunsafepoint.so.MAJOR.MINOR.PATCH.
  set(SUNSAFEPOINT_SONAME "libsunsafepoint.so.${PROJECT_VERSION_MAJOR}")
  set(SUNSAFEPOINT_SHARED_LIB "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so.${PROJECT_VERSION}")
  set(_sunsafepoint_shared_steps
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${SUNSAFEPOINT_LIB_DIR}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${_sunsafepoint_artefacts}/libsunsafepoint.so" "${SUNSAFEPOINT_SHARED_LIB}"
    COMMAND "${CMAKE_COMMAND}" -E create_symlink "libsunsafepoint.so.${PROJECT_VERSION}"
            "${SUNSAFEPOINT_LIB_DIR}/${SUNSAFEPOINT_SONAME}"
    COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SUNSAFEPOINT_SONAME}" "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so")
  set(_sunsafepoint_shared_files "${SUNSAFEPOINT_SHARED_LIB}" "${SUNSAFEPOINT_LIB_DIR}/${SUNSAFEPOINT_SONAME}"
      "${SUNSAFEPOINT_LIB_DIR}/libsunsafepoint.so")
elseif(SUNSAFEPOINT_SHARED_KIND STREQUAL "none")
  set(SUNSAFEPOINT_SHARED_LIB "")
else()
  set(SUNSAFEPOINT_SHARED_LIB "${_sunsafepoint_artefacts}/${_sunsafepoint_shared_name}")
  set(_sunsafepoint_shared_files "${SUNSAFEPOINT_SHARED_LIB}")
  if(_sunsafepoint_implib_name)
    set(SUNSAFEPOINT_IMPLIB "${_sunsafepoint_artefacts}/${_sunsafepoint_implib_name}")
  endif()
endif()
if(SUNSAFEPOINT_SHARED_LIB)
  message(STATUS "sunsafepoint: libraries ${SUNSAFEPOINT_STATIC_LIB}, ${SUNSAFEPOINT_SHARED_LIB}")
  # A cross build's shared library is linked by the toolchain's C compiler.
  if(_sunsafepoint_linker_var)
    list(APPEND _sunsafepoint_cargo_env "${_sunsafepoint_linker_var}=${CMAKE_C_COMPILER}")
  endif()
  set(_sunsafepoint_cargo_command build)
else()
  message(STATUS "sunsafepoint: library ${SUNSAFEPOINT_STATIC_LIB} (static only: no shared libraries on bare metal)")
  set(_sunsafepoint_cargo_command rustc --lib --crate-type staticlib)
endif()
