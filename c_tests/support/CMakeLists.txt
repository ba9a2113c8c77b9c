# The test support's portable maths (tests/support/c/portable_math.h), which the memo checks
# use on every target, against the host's libm: host builds only.
add_executable(portable_math portable_math.c)
add_dependencies(sunsafepoint_c_tests portable_math)
target_link_libraries(portable_math PRIVATE m)
set_target_properties(portable_math PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(portable_math PRIVATE -Wall -Wextra -Wpedantic -Werror)
add_test(NAME support.portable_math COMMAND portable_math)
set_tests_properties(support.portable_math PROPERTIES LABELS c_tests)
