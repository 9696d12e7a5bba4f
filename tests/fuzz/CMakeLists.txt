# libFuzzer targets (configure with clang and -DVELOS_FUZZ=ON; tools/fuzz.sh does): one program
# fuzz_NAME per body of FuzzBodies.hpp. Every library is instrumented for coverage
# (cmake/Sanitizers.cmake); only these programs link libFuzzer's main.
include(${CMAKE_CURRENT_SOURCE_DIR}/bodies.cmake)

add_library(velos_fuzz_bodies STATIC ${VELOS_FUZZ_BODIES})
target_include_directories(velos_fuzz_bodies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_fuzz_bodies PUBLIC ${VELOS_FUZZ_BODY_LIBS})
target_compile_definitions(velos_fuzz_bodies PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos_fuzz_bodies)

set(VELOS_FUZZ_TARGETS scene motion rao wamit accelerometer recording script server_input)
foreach(name IN LISTS VELOS_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE velos_fuzz_bodies)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  velos_warnings(fuzz_${name})
endforeach()

# The recording seed (corpus/recording/session.sqlite): a few ticks of a real session, written by
# the server's own SessionWriter.
add_executable(velos-fuzz-recording-seed MakeRecordingSeed.cpp)
target_link_libraries(velos-fuzz-recording-seed PRIVATE velos_server)
target_compile_definitions(velos-fuzz-recording-seed PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos-fuzz-recording-seed)
