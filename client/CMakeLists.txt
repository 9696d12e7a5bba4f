# velos_client: what a program links to join a session, read its state and act; the script language.
add_library(velos_client STATIC)
target_sources(velos_client PRIVATE
  session/FrameAssembler.cpp session/JoiningClient.cpp session/ScriptedSession.cpp session/SessionClient.cpp session/SessionInputs.cpp
  session/SessionView.cpp
  script/Script.cpp script/ScriptRunner.cpp)
target_include_directories(velos_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_client PUBLIC velos_dds velos_common PRIVATE yaml-cpp)
velos_warnings(velos_client)

add_executable(velos-client apps/velos_client.cpp)
target_link_libraries(velos-client PRIVATE velos_client velos_common CLI11::CLI11 nlohmann_json::nlohmann_json)
velos_warnings(velos-client)

# velos-capture: the renderer (render/) fed by a file's timeline or a live session's.
add_library(velos_capture STATIC capture/LiveTimeline.cpp)
target_include_directories(velos_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_capture PUBLIC velos_client velos_timeline)
velos_warnings(velos_capture)

add_executable(velos-capture apps/velos_capture.cpp)
target_link_libraries(velos-capture PRIVATE velos_capture velos_timeline velos_render CLI11::CLI11)
velos_warnings(velos-capture)
add_subdirectory(web)
