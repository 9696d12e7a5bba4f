# The renderer: pictures of a scene's state, off-screen through OSMesa. Its own room (not under
# client/) because the report of velos-sim (server/) draws with it as much as velos-capture does;
# it depends on the core only and never touches DDS.
add_library(velos_render STATIC)
target_sources(velos_render PRIVATE
  gl/BodyMesh.cpp
  gl/OffscreenContext.cpp
  gl/Renderer.cpp
  output/Image.cpp
  output/VideoWriter.cpp
  scene/Camera.cpp
  scene/DeckModel.cpp
  text/TextPainter.cpp)
target_include_directories(velos_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_render PUBLIC velos_common PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
velos_warnings(velos_render)

# velos_timeline: the timelines of the files VELOS writes (a run, a session recording), for
# velos-capture and the report. Reads the recording through the server's reader.
add_library(velos_timeline STATIC)
target_sources(velos_timeline PRIVATE timeline/Capture.cpp timeline/SessionEvents.cpp timeline/SourceFiles.cpp timeline/Timeline.cpp)
target_include_directories(velos_timeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_timeline PUBLIC velos_render velos_idl PRIVATE velos_session SQLite::SQLite3 nlohmann_json::nlohmann_json)
velos_warnings(velos_timeline)
