# Browser tests: real velos-server, velos-gateway and headless Chromium (puppeteer-core).
# Node and /usr/bin/chromium are required: without them the tests fail (CI installs both).
find_program(NODE node)
set(VELOS_WEB_NO_NODE ${CMAKE_CURRENT_BINARY_DIR}/node-missing.cmake)
file(WRITE ${VELOS_WEB_NO_NODE}
  "message(FATAL_ERROR \"the browser tests need node (and /usr/bin/chromium): run tools/install-deps.sh\")\n")
set(VELOS_WEB_TESTS
  wrong_token
  screenshot_top
  passenger_walks
  crew_door
  designer_pause
  observer_refused
  bad_input
  crowd_discs
  crew_and_designer_actions
  click_go
  replay
  designer_hazard
)

foreach(name IN LISTS VELOS_WEB_TESTS)
  if(NODE)
    add_test(NAME web_${name} COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.mjs)
  else()
    add_test(NAME web_${name} COMMAND ${CMAKE_COMMAND} -P ${VELOS_WEB_NO_NODE})
  endif()
  set_tests_properties(web_${name} PROPERTIES
    ENVIRONMENT "VELOS_BUILD=${CMAKE_BINARY_DIR};VELOS_SOURCE=${PROJECT_SOURCE_DIR};VELOS_WEB_ROOT=${CMAKE_BINARY_DIR}/client/web/dist;NODE_PATH=${PROJECT_SOURCE_DIR}/client/web/node_modules"
    LABELS "integration;web"
    # One at a time: each runs a server, a gateway and a software-rendering browser on 2 cores.
    RESOURCE_LOCK velos_web_browser
    TIMEOUT 120)
endforeach()

# The page's modules in Node alone (no browser, no session): decoding frames, colours.
if(NODE)
  add_test(NAME web_page_modules COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/page_modules.mjs)
else()
  add_test(NAME web_page_modules COMMAND ${CMAKE_COMMAND} -P ${VELOS_WEB_NO_NODE})
endif()
set_tests_properties(web_page_modules PROPERTIES LABELS "unit;web" TIMEOUT 30)
