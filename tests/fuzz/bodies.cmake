# The fuzz targets' bodies (FuzzBodies.hpp): built into the fuzzers (tests/fuzz/CMakeLists.txt,
# clang) and into the regression test (tests/CMakeLists.txt, the normal build).
set(VELOS_FUZZ_BODIES
  ${CMAKE_CURRENT_LIST_DIR}/RecordingBody.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneBody.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ScriptBody.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ServerInputBody.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShipReaderBodies.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Targets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TempInput.cpp)
set(VELOS_FUZZ_BODY_LIBS velos_session velos_client)
