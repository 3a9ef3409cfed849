# Browser-reference tests (label webgl, and gl since they render): toyrun against WebGL2 in
# headless Chromium. The references are committed (tests/webgl/refs), so these tests need no
# browser; see tests/webgl/README.md and docs/fidelity.md.
#
# * webgl/<case>: one test per case of probes.json (run_case.cmake renders with toyrun and runs
#   `toyrun compare` against the reference; a case marked "requires" must still differ, and
#   fails once it matches, so that its mark gets removed).
# * webgl/browser_live (labels webgl, browser): re-renders a few probes in Chromium and compares
#   them with the committed references; skipped (exit 77) when Chromium, node or
#   scripts/webgl/node_modules is missing.
#
# TOYRUN_WEBGL_FEATURES: the "requires" features toyrun is declared to have; such cases must
# then match (e.g. -DTOYRUN_WEBGL_FEATURES="webgl-semantics;stateful-frames").
set(TOYRUN_WEBGL_FEATURES "" CACHE STRING
    "Features of toyrun that webgl cases marked \"requires\" may rely on (webgl-semantics, stateful-frames)")

set(webgl_manifest ${CMAKE_CURRENT_SOURCE_DIR}/probes.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${webgl_manifest})
file(READ ${webgl_manifest} webgl_doc)
string(JSON webgl_count LENGTH "${webgl_doc}" cases)
math(EXPR webgl_last "${webgl_count} - 1")
string(REPLACE ";" "\\;" webgl_features "${TOYRUN_WEBGL_FEATURES}")
foreach(i RANGE ${webgl_last})
  string(JSON name GET "${webgl_doc}" cases ${i} name)
  add_test(NAME webgl/${name}
           COMMAND ${CMAKE_COMMAND} -DTOYRUN=$<TARGET_FILE:toyrun> -DMANIFEST=${webgl_manifest}
                   -DCASE=${name} -DWORK_DIR=${CMAKE_BINARY_DIR}/artifacts/webgl
                   "-DFEATURES=${webgl_features}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(webgl/${name} PROPERTIES LABELS "webgl;gl" TIMEOUT 60)
endforeach()

add_test(NAME webgl/browser_live
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live.sh ${CMAKE_BINARY_DIR}/artifacts/webgl-live)
set_tests_properties(webgl/browser_live PROPERTIES LABELS "webgl;browser" TIMEOUT 180
                     SKIP_RETURN_CODE 77)
