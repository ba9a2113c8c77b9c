# A flight team's mission build in miniature: two applications that each take sunsafepoint,
# built under the team's own toolchain file (which says nothing about Rust).
#
#   cmake -S examples/integrator -B <dir> -DCMAKE_TOOLCHAIN_FILE=<toolchain file> \
#         -DINTEGRATOR_SUNSAFEPOINT=add_subdirectory -DSUNSAFEPOINT_SOURCE_DIR=<checkout>
#   cmake -S examples/integrator -B <dir> -DCMAKE_TOOLCHAIN_FILE=<toolchain file> \
#         -DINTEGRATOR_SUNSAFEPOINT=find_package -DCMAKE_PREFIX_PATH=<prefix of a cross install>
#
# Each application adds the library itself, as two apps of one cFS mission do: the second
# add_subdirectory reuses the first's targets. Each program prints the README's σ_BR and the
# doubles' bit patterns (run.sh compares them with the host's).
cmake_minimum_required(VERSION 3.21)
project(integrator LANGUAGES C)

set(INTEGRATOR_SUNSAFEPOINT "add_subdirectory" CACHE STRING "How the apps take sunsafepoint: add_subdirectory or find_package")
set(SUNSAFEPOINT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "The sunsafepoint checkout (add_subdirectory)")

add_subdirectory(app app_a)
add_subdirectory(app app_b)
