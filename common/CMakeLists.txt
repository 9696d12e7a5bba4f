# velos_common: the deterministic simulation core. No DDS, no OpenGL, no clock, no global state.
add_library(velos_common STATIC)
target_sources(velos_common PRIVATE
  analysis/Arrivals.cpp
  analysis/BatchStats.cpp
  analysis/HazardStats.cpp
  analysis/ImoSimplified.cpp
  analysis/RunRecord.cpp
  crowd/Crowd.cpp
  crowd/Mind.cpp
  crowd/MotionEffects.cpp
  crowd/NeighbourGrid.cpp
  crowd/TiltedWalking.cpp
  crowd/Simulation.cpp
  crowd/WorkerPool.cpp
  hazard/FdsDevices.cpp
  hazard/FloodingWater.cpp
  hazard/HazardTimeline.cpp
  nav/DeckNavigation.cpp
  nav/Polygon.cpp
  scene/HazardPlayer.cpp
  scene/Populate.cpp
  scene/ScenarioRun.cpp
  scene/World.cpp
  scene/SceneError.cpp
  scene/SceneLoader.cpp
  scene/YamlReader.cpp
  io/CsvReader.cpp
  math/FiniteDifference.cpp
  ship/AccelerationWindow.cpp
  ship/AccelerometerRecord.cpp
  ship/InterpolatedMotion.cpp
  ship/MiiCounter.cpp
  ship/MotionHistory.cpp
  ship/PointBatch.cpp
  ship/PointKinematics.cpp
  ship/RaoTable.cpp
  ship/SynthesizedMotion.cpp
  ship/Tipping.cpp
  ship/WaveSpectrum.cpp
)
# Rooms that list their own sources (each adds to velos_common with target_sources).
include(nav/sources.cmake OPTIONAL)
include(crowd/demographics.cmake OPTIONAL)
target_include_directories(velos_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velos_common PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_features(velos_common PUBLIC cxx_std_20)
velos_warnings(velos_common)
