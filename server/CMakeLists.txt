# Adapters from the core to the outside. No simulation logic here.

# velos_session: a session without its transport: the host that applies inputs between ticks,
# and its recording. What the live server and a replay both run.
add_library(velos_session STATIC)
target_sources(velos_session PRIVATE session/SessionHost.cpp session/RecordedRun.cpp recorder/SessionRecording.cpp)
target_include_directories(velos_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_session PUBLIC velos_common velos_idl PRIVATE SQLite::SQLite3)
velos_warnings(velos_session)

# velos_server: the session on DDS: what it reads, what it publishes, the live loop, the replay.
add_library(velos_server STATIC)
target_sources(velos_server PRIVATE
  dds/InputIntake.cpp dds/OverRateNotices.cpp dds/SessionPublisher.cpp dds/WireConvert.cpp
  session/LiveSession.cpp session/Replay.cpp security/Roster.cpp)
target_include_directories(velos_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_server PUBLIC velos_session velos_dds PRIVATE OpenSSL::Crypto)
velos_warnings(velos_server)

# velos_sim_host: in-process runs and batches, their files, the SQLite recorder, the report.
add_library(velos_sim_host STATIC)
target_sources(velos_sim_host PRIVATE
  recorder/TrajectoryDb.cpp
  report/Gnuplot.cpp
  report/HazardReport.cpp
  report/Report.cpp
  report/ReportPictures.cpp
  sim/Batch.cpp
  sim/CaseHazards.cpp
  sim/CaseOutputs.cpp
  sim/RunCommand.cpp
  sim/RunRecordFiles.cpp
  sim/SessionReport.cpp
  sim/Sweep.cpp
  sim/SweepReport.cpp
  verify/TestProgramChecks.cpp
  verify/Verify.cpp
  verify/VerifyReport.cpp)
target_include_directories(velos_sim_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_sim_host PUBLIC velos_common PRIVATE velos_session velos_timeline velos_render SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
velos_warnings(velos_sim_host)
# velos-sim verify runs the paper's example from the source tree unless told another scene.
target_compile_definitions(velos_sim_host PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(export)

add_executable(velos-sim apps/velos_sim.cpp)
target_link_libraries(velos-sim PRIVATE velos_sim_host CLI11::CLI11)
velos_warnings(velos-sim)

add_executable(velos-server apps/velos_server.cpp)
target_link_libraries(velos-server PRIVATE velos_server CLI11::CLI11)
velos_warnings(velos-server)

add_executable(velos-motion apps/velos_motion.cpp)
target_link_libraries(velos-motion PRIVATE velos_common CLI11::CLI11 nlohmann_json::nlohmann_json)
velos_warnings(velos-motion)

# velos-gateway: the session in a web browser (server/gateway/, docs/web-client.md).
add_library(velos_gateway STATIC)
target_sources(velos_gateway PRIVATE
  gateway/BrowserCommand.cpp
  gateway/BrowserMessages.cpp
  gateway/BrowserSeat.cpp
  gateway/Gateway.cpp
  gateway/Glb.cpp
  gateway/Invites.cpp
  gateway/RecordingPlayer.cpp
  gateway/SceneAssets.cpp
  gateway/WebServer.cpp)
target_include_directories(velos_gateway PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_gateway PUBLIC velos_client velos_timeline velos_session Boost::headers OpenSSL::SSL
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
velos_warnings(velos_gateway)

add_executable(velos-gateway apps/velos_gateway.cpp)
target_link_libraries(velos-gateway PRIVATE velos_gateway CLI11::CLI11)
target_compile_definitions(velos-gateway PRIVATE VELOS_WEB_ROOT="${CMAKE_BINARY_DIR}/client/web/dist")
velos_warnings(velos-gateway)
