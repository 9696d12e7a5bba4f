# VELOS_SANITIZE: a comma-separated list of sanitizers (e.g. "address,undefined") that every target
# of the tree is compiled and linked with (tools/sanitize.sh, tools/fuzz.sh). Any UBSan finding
# aborts the program, so that a test that trips one fails instead of printing and passing.
# VELOS_FUZZ (clang only): the fuzz targets of tests/fuzz, and every target instrumented for
# libFuzzer's coverage; only the fuzz targets link libFuzzer's main.
set(VELOS_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(VELOS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(VELOS_SANITIZE)
  add_compile_options(-fsanitize=${VELOS_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VELOS_SANITIZE})
  if(VELOS_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(VELOS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VELOS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
