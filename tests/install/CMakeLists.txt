# The installed package and the ways downstream builds consume it. `install.prefix` runs
# `cmake --install` into a fresh prefix under the build tree and checks what it laid out;
# the consumer tests then build c_tests/consumers against it (find_package), from the source
# tree (add_subdirectory), and with plain `cc` and pkg-config, and run the result.
if(NOT SUNSAFEPOINT_INSTALL)
  return()
endif()

set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_consumer_args
  -DCONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/c_tests/consumers
  -DSUNSAFEPOINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DPREFIX=${_prefix}
  -DVERSION=${PROJECT_VERSION}
  "-DGENERATOR=${CMAKE_GENERATOR}"
  -DC_COMPILER=${CMAKE_C_COMPILER}
  -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
  -DCTEST=${CMAKE_CTEST_COMMAND})

add_test(NAME install.prefix
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${_prefix}
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
          -DVERSION=${PROJECT_VERSION} -DSONAME=${SUNSAFEPOINT_SONAME} -DOBJDUMP=${CMAKE_OBJDUMP}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake")
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP sunsafepoint_prefix)

foreach(mode find_package find_package_next_major add_subdirectory)
  add_test(NAME consumer.cmake.${mode}
    COMMAND "${CMAKE_COMMAND}" -DMODE=${mode} -DWORK_DIR=${_work}/${mode} ${_consumer_args}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake")
endforeach()
set_tests_properties(consumer.cmake.find_package consumer.cmake.find_package_next_major
  PROPERTIES FIXTURES_REQUIRED sunsafepoint_prefix)

foreach(linkage shared static)
  add_test(NAME consumer.pkg_config.${linkage}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/pkg_config.sh" ${linkage}
            "${_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "${CMAKE_C_COMPILER}"
            "${PROJECT_SOURCE_DIR}/c_tests/consumers/consumer.c" "${_work}/pkg_config" "${PROJECT_VERSION}"
            "${CMAKE_OBJDUMP}")
  set_tests_properties(consumer.pkg_config.${linkage} PROPERTIES FIXTURES_REQUIRED sunsafepoint_prefix)
endforeach()
