# Navigation room: deck meshes, navmeshes, distance fields (real assimp, real Recast/Detour).
velos_test(test_nav unit
  SOURCES unit/nav/TestDeckMesh.cpp unit/nav/TestNavMesh.cpp unit/nav/TestDistanceField.cpp unit/nav/TestPolygon.cpp
  LIBS velos_common)
