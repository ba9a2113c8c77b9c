# The Rust target a cross build derives from its C compiler, and the refusals of a given one,
# configured with the Debian cross compilers (run.sh). They are installed by the cross stage,
# which runs this test (tests/cross/run.sh: ctest -L cross_compilers); other stages leave it out.
add_test(NAME rust_target.toolchains COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh")
set_tests_properties(rust_target.toolchains PROPERTIES LABELS cross_compilers TIMEOUT 600)
