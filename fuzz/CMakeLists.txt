# libFuzzer targets (clang only), one executable per fuzz_<name>.cpp, each with its seed corpus in
# corpus/<name>/. Configured by PATHPACE_BUILD_FUZZERS=ON, normally together with
# PATHPACE_SANITIZE=ON (ASan + UBSan); tools/fuzz builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PATHPACE_BUILD_FUZZERS needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}")
endif()
file(GLOB PATHPACE_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(PATHPACE_FUZZ_TARGETS)
foreach(_source ${PATHPACE_FUZZ_SOURCES})
  get_filename_component(_name ${_source} NAME_WE)
  add_executable(${_name} ${_source})
  target_link_libraries(${_name} PRIVATE pathpace_core)
  target_compile_options(${_name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
  list(APPEND PATHPACE_FUZZ_TARGETS ${_name})
endforeach()
add_custom_target(pathpace_fuzzers DEPENDS ${PATHPACE_FUZZ_TARGETS})
