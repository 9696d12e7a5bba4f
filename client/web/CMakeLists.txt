# The browser page, bundled from client/web/src by esbuild (node_modules from npm ci, tools/install-deps.sh).
set(VELOS_WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(VELOS_WEB_DIST ${CMAKE_BINARY_DIR}/client/web/dist)
set(VELOS_ESBUILD ${VELOS_WEB_DIR}/node_modules/.bin/esbuild)

set(VELOS_WEB_SOURCES
  src/api.js
  src/areas.js
  src/bodies.js
  src/camera.js
  src/colours.js
  src/connection.js
  src/controls.js
  src/crowdpoints.js
  src/deck.js
  src/deckz.js
  src/doors.js
  src/eventlog.js
  src/hud.js
  src/input.js
  src/labels.js
  src/main.js
  src/messages.js
  src/pointer.js
  src/protocol.js
  src/replay.js
  src/sceneview.js
  src/ship.js
  src/state.js
  src/vr.js
)
list(TRANSFORM VELOS_WEB_SOURCES PREPEND ${VELOS_WEB_DIR}/)

# Checked at build time, not configure time, so that configuring works before `npm ci` has run.
set(VELOS_WEB_CHECK ${CMAKE_CURRENT_BINARY_DIR}/check-esbuild.cmake)
file(WRITE ${VELOS_WEB_CHECK}
  "if(NOT EXISTS \"${VELOS_ESBUILD}\")\n"
  "  message(FATAL_ERROR \"velos_web: ${VELOS_ESBUILD} is missing: run tools/install-deps.sh (it runs npm ci in client/web)\")\n"
  "endif()\n")

add_custom_command(
  OUTPUT ${VELOS_WEB_DIST}/app.js ${VELOS_WEB_DIST}/app.js.map
  COMMAND ${CMAKE_COMMAND} -P ${VELOS_WEB_CHECK}
  COMMAND ${VELOS_ESBUILD} ${VELOS_WEB_DIR}/src/main.js --bundle --format=esm --minify --sourcemap
          --target=es2020 --log-level=warning --outfile=${VELOS_WEB_DIST}/app.js
  DEPENDS ${VELOS_WEB_SOURCES} ${VELOS_WEB_DIR}/package-lock.json
  WORKING_DIRECTORY ${VELOS_WEB_DIR}
  COMMENT "Bundling the web page (esbuild)"
  VERBATIM)

add_custom_command(
  OUTPUT ${VELOS_WEB_DIST}/index.html ${VELOS_WEB_DIST}/style.css
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VELOS_WEB_DIST}
  COMMAND ${CMAKE_COMMAND} -E copy ${VELOS_WEB_DIR}/index.html ${VELOS_WEB_DIR}/style.css ${VELOS_WEB_DIST}/
  DEPENDS ${VELOS_WEB_DIR}/index.html ${VELOS_WEB_DIR}/style.css
  VERBATIM)

add_custom_target(velos_web ALL
  DEPENDS ${VELOS_WEB_DIST}/app.js ${VELOS_WEB_DIST}/index.html ${VELOS_WEB_DIST}/style.css)
