# Every test runs under ctest: GoogleTest (native), pytest (Python module), and the headless
# Blender suite once per Blender (3.4 binary, 4.5 and 5.0 bpy modules).
find_package(GTest REQUIRED)
file(GLOB PATHPACE_NATIVE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/*.cpp)
add_executable(pathpace_native_tests ${PATHPACE_NATIVE_TESTS})
target_link_libraries(pathpace_native_tests PRIVATE pathpace_core GTest::gtest GTest::gtest_main)
add_test(NAME native COMMAND pathpace_native_tests --gtest_brief=1)

# Formatting and lint (ruff, clang-format): tools/lint; tools/format fixes what it reports.
add_test(NAME lint COMMAND ${CMAKE_SOURCE_DIR}/tools/lint)

# The build and test scripts themselves (tools/build must fail when the build fails).
add_test(NAME tools COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools)

# pytest on the assembled package (build/pathpace) with the interpreter the module was built for.
add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python PROPERTIES ENVIRONMENT "PATHPACE_PACKAGE_PARENT=${CMAKE_BINARY_DIR}")

# The headless Blender suite, once per Blender: the Debian binary (3.4, legacy actions) and the
# bpy modules from PyPI in their own venvs (4.5 and 5.0, slotted actions). A missing Blender is
# a loud skip (exit 77), see tests/blender/run_blender.
set(PATHPACE_BLENDER_BINARY "blender" CACHE STRING "Blender binary for the 3.4 suite")
set(PATHPACE_BPY_VENVS "4.5;5.0" CACHE STRING "bpy versions with a venv at .venv-bpy-<version>")
# The hostile-input suite (tests/hostile: NaN / inf / huge values, linked and locked data,
# mirrored and zero-scale parents, wrong types, limits) runs the same way, as hostile-<version>.
set(_blender_tests)
foreach(_suite blender hostile)
  add_test(NAME ${_suite}-3.4
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender --suite ${CMAKE_CURRENT_SOURCE_DIR}/${_suite} 3.4
                   ${PATHPACE_PACKAGE_DIR} ${PATHPACE_BLENDER_BINARY})
  list(APPEND _blender_tests ${_suite}-3.4)
  foreach(_version ${PATHPACE_BPY_VENVS})
    add_test(NAME ${_suite}-${_version}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender --suite ${CMAKE_CURRENT_SOURCE_DIR}/${_suite}
                     ${_version} ${PATHPACE_PACKAGE_DIR} ${CMAKE_SOURCE_DIR}/.venv-bpy-${_version}/bin/python)
    list(APPEND _blender_tests ${_suite}-${_version})
  endforeach()
endforeach()
set_tests_properties(${_blender_tests} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# A hang in the native tests (a regression of a fuzzing finding) fails after 5 minutes, not 25.
set_tests_properties(native PROPERTIES TIMEOUT 300)
