include(GoogleTest)

add_library(velos_test_support STATIC support/Process.cpp support/TempFiles.cpp support/WireTap.cpp)
target_include_directories(velos_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_test_support PUBLIC velos_common velos_dds)
velos_warnings(velos_test_support)

# velos_test(NAME LABEL [SERIAL] SOURCES... LIBS ...): one GoogleTest program; each TEST a CTest test
# carrying LABEL and a timeout, so `ctest -L unit` runs one label and nothing hangs.
function(velos_test name label)
  cmake_parse_arguments(T "SERIAL" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} velos_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    VELOS_SIM="$<TARGET_FILE:velos-sim>"
    VELOS_SERVER="$<TARGET_FILE:velos-server>"
    VELOS_CLIENT="$<TARGET_FILE:velos-client>"
    VELOS_MOTION="$<TARGET_FILE:velos-motion>"
    VELOS_CAPTURE="$<TARGET_FILE:velos-capture>"
    VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VELOS_SCENE="${PROJECT_SOURCE_DIR}/scenes/ropax-deck5")
  velos_warnings(${name})
  if(T_SERIAL)  # heavy on both cores: alone, so that it does not starve timed session tests
    set(serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${label}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} TIMEOUT ${T_TIMEOUT} ${serial})
endfunction()

velos_test(test_common unit
  SOURCES unit/common/TestArrivals.cpp unit/common/TestAvatars.cpp unit/common/TestBehaviours.cpp unit/common/TestNeighbourGrid.cpp
          unit/common/TestPointKinematics.cpp unit/common/TestSceneLoader.cpp
          unit/common/TestSimulation.cpp unit/common/TestTiltedWalking.cpp unit/common/TestVelocityUpdate.cpp unit/common/TestWallBehaviours.cpp
  LIBS velos_common)
add_subdirectory(unit/ship)
include(unit/nav/tests.cmake OPTIONAL)
include(unit/demographics/tests.cmake OPTIONAL)
velos_test(test_hazard unit SOURCES unit/hazard/TestHazardTimeline.cpp unit/hazard/TestFdsDevices.cpp unit/hazard/TestFloodingWater.cpp LIBS velos_common)
velos_test(test_hazard_scenes integration SOURCES integration/TestHazardScenes.cpp LIBS velos_common)
velos_test(test_hazard_stats unit SOURCES unit/hazard/TestHazardStats.cpp LIBS velos_sim_host)
velos_test(test_hazard_batch integration SOURCES integration/TestHazardBatch.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_hazard_batch velos-sim)
velos_test(test_idl unit SOURCES unit/idl/TestWireTypes.cpp unit/idl/TestTopicQos.cpp LIBS velos_idl velos_dds)
velos_test(test_server unit SOURCES unit/server/TestWireConvert.cpp unit/server/TestSessionHost.cpp unit/server/TestRecordingDamage.cpp
  unit/server/TestOverRateNotices.cpp
  LIBS velos_server)
velos_test(test_client unit SOURCES unit/client/TestSessionView.cpp unit/client/TestFrameAssembler.cpp unit/client/TestJoinWindows.cpp
  LIBS velos_client)
velos_test(test_client_script unit SOURCES unit/client/TestScript.cpp LIBS velos_client velos_common)
include(fuzz/bodies.cmake)  # the fuzz targets' bodies, replayed over their seeds and reproducers
velos_test(test_fuzz_regressions unit SOURCES unit/fuzz/TestFuzzRegressions.cpp ${VELOS_FUZZ_BODIES} LIBS ${VELOS_FUZZ_BODY_LIBS})

velos_test(test_integration integration TIMEOUT 240
  SOURCES integration/TestServerClientSession.cpp integration/TestCommandLine.cpp
          integration/TestVelosMotionCli.cpp integration/TestCrowdNavigation.cpp integration/TestVelosSimBatch.cpp
          integration/TestVelosSimSweep.cpp
  LIBS velos_common nlohmann_json::nlohmann_json)
add_dependencies(test_integration velos-sim velos-server velos-client velos-motion)
velos_test(test_sessions integration TIMEOUT 240
  SOURCES integration/TestMultiUserSession.cpp
  LIBS velos_client SQLite::SQLite3 nlohmann_json::nlohmann_json)
add_dependencies(test_sessions velos-server velos-client velos-sim)
# Apart from test_sessions so that the sanitizer build in CI has it without velos-sim's cost.
velos_test(test_session_clients integration TIMEOUT 240 SOURCES integration/TestSessionClients.cpp LIBS velos_client)
add_dependencies(test_session_clients velos-server velos-client)
velos_test(test_discovery integration TIMEOUT 120 SOURCES integration/TestDiscoveryServer.cpp LIBS velos_dds)
add_dependencies(test_discovery velos-server velos-client)
velos_test(test_security integration TIMEOUT 180 SOURCES integration/TestSecureSession.cpp LIBS velos_client velos_server)
add_dependencies(test_security velos-server)
velos_test(test_hazard_session integration TIMEOUT 120 SOURCES integration/TestHazardSession.cpp LIBS velos_client SQLite::SQLite3)
add_dependencies(test_hazard_session velos-server)
velos_test(test_resume integration TIMEOUT 240 SOURCES integration/TestResumeSession.cpp LIBS velos_client velos_server)
add_dependencies(test_resume velos-server)

velos_test(test_verification verification TIMEOUT 300
  SOURCES verification/ship/TestAnalyticMotion.cpp verification/ship/TestMiiRate.cpp
          verification/ship/TestSynthesis.cpp verification/crowd/TestImoStairs.cpp
          verification/crowd/TestImoVerification.cpp verification/crowd/TestImoExitAllocation.cpp
          verification/crowd/TestImoStaircase.cpp verification/crowd/TestCounterflowLanes.cpp
  LIBS velos_common)

# velos-bench: Google Benchmark programs whose figures docs/performance.md records. Run by hand
# (build/tests/velos-bench); CI only checks that it runs.
add_executable(velos-bench bench/BenchShipPoints.cpp bench/BenchCrowdStep.cpp)
target_link_libraries(velos-bench PRIVATE velos_common benchmark::benchmark)
target_compile_definitions(velos-bench PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos-bench)
add_test(NAME integration.bench.runs
         COMMAND velos-bench --benchmark_min_time=0.01 --benchmark_filter=BM_PointBatch/1000$)
set_tests_properties(integration.bench.runs PROPERTIES LABELS integration TIMEOUT 60)

# velos-vs-detour: our step beside DetourCrowd on the same work (tools/bench prints the table).
add_executable(velos-vs-detour bench/BenchVsDetour.cpp)
target_link_libraries(velos-vs-detour PRIVATE velos_common RecastNavigation::DetourCrowd RecastNavigation::Detour CLI11::CLI11
                      nlohmann_json::nlohmann_json)
velos_warnings(velos-vs-detour)

# velos-session-bench: frame latency, step time beside a slow subscriber and a reliable recorder,
# between processes over shared memory; figures in docs/session-performance.md. Run by hand
# (build/tests/velos-session-bench); CI only checks that a short run works.
add_executable(velos-session-bench bench/BenchSessionLatency.cpp)
target_link_libraries(velos-session-bench PRIVATE velos_server velos_client velos_test_support CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(velos-session-bench PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos-session-bench)
add_test(NAME integration.session_bench.runs COMMAND velos-session-bench --quick)
set_tests_properties(integration.session_bench.runs PROPERTIES LABELS integration TIMEOUT 120)

# velos-soak: a session soaked with joins and leaves, a silent subscriber and a flooding client,
# against the same session undisturbed; figures in docs/soak.md. The whole soak (10 min) is run by
# hand (build/tests/velos-soak); CI runs the short variant, whose correctness checks (every join
# gets in, the recording holds every accepted input) fail it, its rate and memory only printed.
add_executable(velos-soak bench/BenchSoak.cpp bench/SoakAudit.cpp)
target_link_libraries(velos-soak PRIVATE velos_server velos_client velos_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(velos-soak PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VELOS_SERVER="$<TARGET_FILE:velos-server>" VELOS_CLIENT="$<TARGET_FILE:velos-client>")
add_dependencies(velos-soak velos-server velos-client)
velos_warnings(velos-soak)
add_test(NAME integration.soak.quick COMMAND velos-soak --quick)
set_tests_properties(integration.soak.quick PROPERTIES LABELS integration TIMEOUT 240 RUN_SERIAL TRUE)

# The large-deck benchmark scenes (tools/make-large-deck.py) load and run.
add_test(NAME integration.large_deck.GeneratedSceneRuns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenes/TestLargeDeck.sh $<TARGET_FILE:velos-sim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/large-deck $<TARGET_FILE:velos-vs-detour>)
set_tests_properties(integration.large_deck.GeneratedSceneRuns PROPERTIES LABELS integration TIMEOUT 120)

# The whole-ship scene (tools/make-ropax-full.py): what its generator writes, and it runs.
add_test(NAME integration.ropax_full.GeneratedSceneRunsEveryoneArrives
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenes/TestRopaxFull.sh $<TARGET_FILE:velos-sim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/ropax-full)
set_tests_properties(integration.ropax_full.GeneratedSceneRunsEveryoneArrives PROPERTIES LABELS integration TIMEOUT 300)

# Batches on Slurm: a real single-node Slurm (munged, slurmctld, slurmd) started in the test's own
# folder on loopback ports, a sharded batch submitted through tools/slurm/submit-batch.sh, its
# merge compared with a local batch byte for byte (docs/slurm.md). Skipped where Slurm cannot start.
add_test(NAME integration.slurm.ShardedBatchEqualsLocal
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/TestSlurmBatch.sh $<TARGET_FILE:velos-sim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/slurm-batch)
set_tests_properties(integration.slurm.ShardedBatchEqualsLocal PROPERTIES LABELS integration TIMEOUT 900 SKIP_RETURN_CODE 77)

# The renderer through a real OSMesa context: pixels, golden images (tests/data/render/golden).
velos_test(test_render integration SOURCES integration/render/TestRenderPixels.cpp integration/render/TestGoldenImages.cpp
  LIBS velos_render)
velos_test(test_timeline unit SOURCES unit/render/TestTimeline.cpp unit/render/TestDeckModel.cpp LIBS velos_timeline)
velos_test(test_capture integration TIMEOUT 300 SOURCES integration/TestCapture.cpp LIBS velos_render velos_timeline SQLite::SQLite3)
add_dependencies(test_capture velos-sim velos-server velos-capture)

# velos-render-bench: frames per second of the renderer and of the whole capture at 1280x720;
# figures in docs/performance.md. Run by hand; CI only checks that it runs.
add_executable(velos-render-bench bench/BenchCapture.cpp)
target_link_libraries(velos-render-bench PRIVATE velos_render benchmark::benchmark)
target_compile_definitions(velos-render-bench PRIVATE VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos-render-bench)
add_test(NAME integration.render_bench.runs
         COMMAND velos-render-bench --benchmark_min_time=0.01 --benchmark_filter=BM_RenderPicture/1000$)
set_tests_properties(integration.render_bench.runs PROPERTIES LABELS integration TIMEOUT 60)

# The size of the ship's effect on walking against what people measured (docs/model.md).
velos_test(test_motion_validity verification TIMEOUT 300
  SOURCES verification/motion/TestTiltedDeckWalking.cpp
  LIBS velos_common)

# velos-sim's export of a run to JuPedSim's SQLite trajectories (docs/jupedsim-export.md).
velos_test(test_export integration TIMEOUT 240 SOURCES integration/TestJuPedSimExport.cpp LIBS velos_export SQLite::SQLite3)
add_dependencies(test_export velos-sim)

# velos-sim verify: the one verification report, run quick as CI does (docs/verification.md).
velos_test(test_verify verification SERIAL TIMEOUT 900 SOURCES integration/TestVelosSimVerify.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_verify PRIVATE VELOS_TESTS_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_verify velos-sim test_verification test_motion_validity)

# The page in a real browser (headless Chromium through puppeteer-core).
add_subdirectory(web)

# velos-gateway between a real server and WebSocket clients (Boost.Beast).
add_library(velos_test_web_support STATIC support/WebSocketClient.cpp support/LiveGateway.cpp support/OpenDeckScene.cpp)
target_include_directories(velos_test_web_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_test_web_support PUBLIC velos_test_support Boost::headers OpenSSL::SSL Threads::Threads)
target_compile_definitions(velos_test_web_support PRIVATE VELOS_SERVER="$<TARGET_FILE:velos-server>"
  VELOS_GATEWAY="$<TARGET_FILE:velos-gateway>" VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
velos_warnings(velos_test_web_support)
velos_test(test_gateway_unit unit SOURCES unit/gateway/TestBrowserCommand.cpp unit/gateway/TestBrowserMessages.cpp
  unit/gateway/TestInvites.cpp unit/gateway/TestRecordingPlayer.cpp LIBS velos_gateway assimp::assimp)
velos_test(test_gateway integration TIMEOUT 240 SOURCES integration/TestGateway.cpp
  LIBS velos_test_web_support SQLite::SQLite3 nlohmann_json::nlohmann_json)
target_compile_definitions(test_gateway PRIVATE VELOS_GATEWAY="$<TARGET_FILE:velos-gateway>")
add_dependencies(test_gateway velos-server velos-gateway)
add_executable(velos-gateway-bench bench/BenchGateway.cpp)
target_link_libraries(velos-gateway-bench PRIVATE velos_test_web_support velos_client CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(velos-gateway-bench PRIVATE VELOS_SERVER="$<TARGET_FILE:velos-server>" VELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(velos-gateway-bench velos-server velos-gateway)
velos_warnings(velos-gateway-bench)
