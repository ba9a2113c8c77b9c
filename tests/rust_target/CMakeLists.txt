# The Rust target a cross build derives from its C compiler (cmake/SunsafepointRustTarget.cmake),
# checked on the build machine with the macros of each processor's compiler, and the refusal
# of a target whose float ABI contradicts the compiler's (with this build's rustc).
set(_module "${PROJECT_SOURCE_DIR}/cmake/SunsafepointRustTarget.cmake")
add_test(NAME rust_target.derived
  COMMAND "${CMAKE_COMMAND}" -DMODULE=${_module} -P "${CMAKE_CURRENT_SOURCE_DIR}/derive.cmake")
add_test(NAME rust_target.float_abi_refused
  COMMAND "${CMAKE_COMMAND}" -DMODULE=${_module} -DRUSTC=${SUNSAFEPOINT_RUSTC} -P "${CMAKE_CURRENT_SOURCE_DIR}/refuse.cmake")
set_tests_properties(rust_target.float_abi_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "thumbv7em-none-eabi accepted.*the Rust target thumbv7em-none-eabihf.*contradicts the C compiler.*the float ABI: thumbv7em-none-eabihf uses the hard-float ABI")
