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

# sunsafepoint_math_variant(OUT RUSTC TRIPLE FLAGS MODE): the code variant build.rs chooses
# for TRIPLE (empty: the host) with the codegen flags FLAGS (a list) and
# SUNSAFEPOINT_HARDWARE_MATH MODE, as build.rs writes it (`sqrt=…,product=…,finite=…`), with
# OUT_SQRT, OUT_PRODUCT and OUT_FINITE in words and OUT_UNSTABLE (whether it needs
# core::f64::math). The same rules as build.rs's Target::variant, which checks that it
# agrees.
function(sunsafepoint_math_variant out rustc triple flags mode)
  sunsafepoint_rust_features(features "${rustc}" "${triple}" ${flags})
  set(arch "${features_ARCH}")
  set(abi "${features_ABI}")
  foreach(feature vfp2 vfp4 fp-armv8 mclass soft-float d sse2 neon fma)
    string(MAKE_C_IDENTIFIER "${feature}" name)
    set(has_${name} FALSE)
    if(feature IN_LIST features)
      set(has_${name} TRUE)
    endif()
  endforeach()
  set(arm_fpu FALSE)
  if(has_vfp2 AND NOT has_soft_float)
    set(arm_fpu TRUE)
  endif()
  set(spe FALSE)
  if(abi STREQUAL "spe")
    set(spe TRUE)
  endif()
  set(double FALSE)
  set(sqrt FALSE)
  set(fma FALSE)
  if(arch STREQUAL "arm")
    set(double ${arm_fpu})
    set(sqrt ${arm_fpu})
    if(arm_fpu AND (has_vfp4 OR has_fp_armv8 OR has_mclass))
      set(fma TRUE)
    endif()
  elseif(arch MATCHES "^riscv(32|64)$")
    set(double ${has_d})
    set(sqrt ${has_d})
    set(fma ${has_d})
  elseif(arch MATCHES "^powerpc(64)?$")
    if(NOT spe)
      set(double TRUE)
      set(fma TRUE)
    endif()
  elseif(arch MATCHES "^sparc(64)?$")
    set(double TRUE)
    set(sqrt TRUE)
  elseif(arch MATCHES "^x86(_64)?$")
    set(double ${has_sse2})
    set(fma ${has_fma})
  elseif(arch STREQUAL "aarch64")
    set(double ${has_neon})
  endif()
  if(mode STREQUAL "off")
    set(sqrt FALSE)
    set(fma FALSE)
  endif()
  if(sqrt)
    set(sqrt_name instruction)
    set(sqrt_words "the processor's instruction")
  elseif(fma AND NOT arch MATCHES "^(x86|x86_64|aarch64)$")
    set(sqrt_name newton)
    set(sqrt_words "Newton's iteration on the fused multiply-add")
  else()
    set(sqrt_name libm)
    set(sqrt_words "the libm crate's")
  endif()
  set(product_name dekker)
  set(product_words "Dekker's")
  if(fma)
    set(product_name fma)
    set(product_words "the processor's fused multiply-add")
  endif()
  set(finite_name class)
  set(finite_words "by class (doubles in software)")
  if(double)
    set(finite_name product)
    set(finite_words "by product (doubles in hardware)")
  endif()
  set(unstable FALSE)
  if(sqrt OR fma)
    set(unstable TRUE)
  endif()
  set(${out} "sqrt=${sqrt_name},product=${product_name},finite=${finite_name}" PARENT_SCOPE)
  set(${out}_SQRT "${sqrt_words}" PARENT_SCOPE)
  set(${out}_PRODUCT "${product_words}" PARENT_SCOPE)
  set(${out}_FINITE "${finite_words}" PARENT_SCOPE)
  set(${out}_UNSTABLE ${unstable} PARENT_SCOPE)
endfunction()

# sunsafepoint_core_float_math(OUT RUSTC): whether RUSTC, with RUSTC_BOOTSTRAP=1, accepts the
# unstable core::f64::math the hardware variants use (compiled for the host).
function(sunsafepoint_core_float_math out rustc)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/sunsafepoint_probe")
  file(WRITE "${dir}/core_float_math.rs" "#![no_std]\n#![feature(core_float_math)]\n"
    "pub fn f(x: f64) -> f64 { core::f64::math::mul_add(core::f64::math::sqrt(x), x, x) }\n")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env RUSTC_BOOTSTRAP=1 "${rustc}" --edition=2021 --crate-type=lib
                          --emit=metadata --out-dir "${dir}" "${dir}/core_float_math.rs"
    RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(status EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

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
  # The C compiler's own object, whose build attributes tell what the macros cannot (a D16
  # FPU) and which the library's objects are compared with after the build.
  sunsafepoint_compiler_probe(SUNSAFEPOINT_PROBE_OBJECT)
  if(SUNSAFEPOINT_PROBE_OBJECT)
    if(NOT CMAKE_READELF)
      find_program(CMAKE_READELF NAMES readelf llvm-readelf)
    endif()
    if(NOT CMAKE_READELF)
      message(FATAL_ERROR "sunsafepoint: no readelf (CMAKE_READELF) to compare the library's objects with the C compiler's")
    endif()
    sunsafepoint_object_attributes(_sunsafepoint_probe "${CMAKE_READELF}" "${SUNSAFEPOINT_PROBE_OBJECT}")
  endif()
  if(SUNSAFEPOINT_RUST_TARGET)
    set(SUNSAFEPOINT_TRIPLE "${SUNSAFEPOINT_RUST_TARGET}")
    set(_sunsafepoint_triple_why "given (SUNSAFEPOINT_RUST_TARGET)")
  else()
    sunsafepoint_rust_triple(SUNSAFEPOINT_TRIPLE "${_sunsafepoint_c_ARCH}" "${_sunsafepoint_c_FLOAT}" "${CMAKE_SYSTEM_NAME}")
    if(NOT SUNSAFEPOINT_TRIPLE)
      set(_sunsafepoint_why_not "")
      if(_sunsafepoint_c_WHY_NOT)
        set(_sunsafepoint_why_not ": ${_sunsafepoint_c_WHY_NOT}")
      endif()
      message(FATAL_ERROR "sunsafepoint: cannot tell the Rust target for this C compiler "
        "(${_sunsafepoint_compiler_command}: ${_sunsafepoint_c_WHY}; CMAKE_SYSTEM_NAME "
        "${CMAKE_SYSTEM_NAME})${_sunsafepoint_why_not}. Name it with -DSUNSAFEPOINT_RUST_TARGET=<triple> or the "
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
    if(_sunsafepoint_probe_ELF)
      sunsafepoint_rust_features(_sunsafepoint_features "${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}" ${_sunsafepoint_rustflags})
      sunsafepoint_attribute_rustflags(_sunsafepoint_attribute_flags _sunsafepoint_probe "${_sunsafepoint_features}")
      if(_sunsafepoint_attribute_flags)
        list(APPEND _sunsafepoint_rustflags ${_sunsafepoint_attribute_flags})
        set(_sunsafepoint_rustflags_why "derived with the target and from the C compiler's object (Tag_FP_arch '${_sunsafepoint_probe_Tag_FP_arch}')")
      endif()
    endif()
  endif()
  sunsafepoint_check_rust_target("${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}" "${_sunsafepoint_rustflags}"
    _sunsafepoint_c _sunsafepoint_probe "${_sunsafepoint_compiler_command}")
  message(STATUS "sunsafepoint: C compiler: ${_sunsafepoint_compiler_command}")
  message(STATUS "sunsafepoint: Rust target ${SUNSAFEPOINT_TRIPLE}, ${_sunsafepoint_triple_why}")
  list(JOIN _sunsafepoint_rustflags " " _sunsafepoint_rustflags_text)
  if(NOT _sunsafepoint_rustflags_text)
    set(_sunsafepoint_rustflags_text "(none)")
  endif()
  message(STATUS "sunsafepoint: Rust flags ${_sunsafepoint_rustflags_text}, ${_sunsafepoint_rustflags_why}")
  # Where `core` comes from: installed with the toolchain where it is, else built from the
  # standard library's source; `source` builds it from source always. The library's code is
  # the same either way (tests/cross/run.sh compares it).
  sunsafepoint_setting(SUNSAFEPOINT_CORE STRING "Where the target's core comes from: auto (installed, else built from source) or source" auto)
  set_property(CACHE SUNSAFEPOINT_CORE PROPERTY STRINGS auto source)
  if(NOT SUNSAFEPOINT_CORE MATCHES "^(auto|source)$")
    message(FATAL_ERROR "SUNSAFEPOINT_CORE is '${SUNSAFEPOINT_CORE}'; want auto or source")
  endif()
  sunsafepoint_core_source(_sunsafepoint_build_std _sunsafepoint_core_why "${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}"
    ${SUNSAFEPOINT_CORE})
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

# The code variant of the core's float toolbox (build.rs): square root, exact product and
# finiteness test follow from the target and SUNSAFEPOINT_HARDWARE_MATH alone: auto, the
# processor's instructions where the target has them; off, never. Configure computes it as
# build.rs does (sunsafepoint_math_variant), prints it, records it in the installed package,
# and, in a cross build, hands it to build.rs, which fails if it chooses another. Every
# variant gives the same bits; only instruction counts differ.
sunsafepoint_setting(SUNSAFEPOINT_HARDWARE_MATH STRING "The processor's square root and FMA in the library: auto or off" auto)
set_property(CACHE SUNSAFEPOINT_HARDWARE_MATH PROPERTY STRINGS auto off)
if(NOT SUNSAFEPOINT_HARDWARE_MATH MATCHES "^(auto|off)$")
  message(FATAL_ERROR "SUNSAFEPOINT_HARDWARE_MATH is '${SUNSAFEPOINT_HARDWARE_MATH}'; want auto or off")
endif()
# (auto is build.rs's default: not passed, so that a plain `cargo build` of the same target
# directory does not rerun build.rs.)
if(SUNSAFEPOINT_HARDWARE_MATH STREQUAL "off")
  list(APPEND _sunsafepoint_cargo_env "SUNSAFEPOINT_HARDWARE_MATH=off")
endif()
if(_sunsafepoint_cargo_target_args)
  sunsafepoint_math_variant(SUNSAFEPOINT_MATH_VARIANT "${SUNSAFEPOINT_RUSTC}" "${SUNSAFEPOINT_TRIPLE}"
    "${_sunsafepoint_rustflags}" ${SUNSAFEPOINT_HARDWARE_MATH})
  list(APPEND _sunsafepoint_cargo_env "SUNSAFEPOINT_MATH_VARIANT=${SUNSAFEPOINT_MATH_VARIANT}")
else()
  sunsafepoint_math_variant(SUNSAFEPOINT_MATH_VARIANT "${SUNSAFEPOINT_RUSTC}" "" "" ${SUNSAFEPOINT_HARDWARE_MATH})
endif()
if(SUNSAFEPOINT_MATH_VARIANT_UNSTABLE)
  # The instructions are reached through core::f64::math, unstable.
  sunsafepoint_core_float_math(_sunsafepoint_core_float_math "${SUNSAFEPOINT_RUSTC}")
  if(NOT _sunsafepoint_core_float_math)
    message(FATAL_ERROR "sunsafepoint: the code variant for ${SUNSAFEPOINT_TRIPLE} (${SUNSAFEPOINT_MATH_VARIANT}) "
      "reaches the processor's instructions through core::f64::math, which ${SUNSAFEPOINT_RUSTC} "
      "(${_sunsafepoint_rustc_version}) does not have even with RUSTC_BOOTSTRAP=1: use a newer Rust, "
      "or -DSUNSAFEPOINT_HARDWARE_MATH=off for the variant without the instructions.")
  endif()
  list(APPEND _sunsafepoint_cargo_env RUSTC_BOOTSTRAP=1)
  set(_sunsafepoint_math_why "; needs core::f64::math (unstable): cargo runs with RUSTC_BOOTSTRAP=1")
else()
  set(_sunsafepoint_math_why "; stable Rust")
endif()
message(STATUS "sunsafepoint: code variant ${SUNSAFEPOINT_MATH_VARIANT} (SUNSAFEPOINT_HARDWARE_MATH "
  "${SUNSAFEPOINT_HARDWARE_MATH}: square root ${SUNSAFEPOINT_MATH_VARIANT_SQRT}, exact product "
  "${SUNSAFEPOINT_MATH_VARIANT_PRODUCT}, finiteness test ${SUNSAFEPOINT_MATH_VARIANT_FINITE})${_sunsafepoint_math_why}")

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
