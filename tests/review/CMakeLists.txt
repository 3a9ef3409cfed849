# review/browser (labels browser, cli): the review page (toyrun report html, toyrun compare
# --html) opened from file:// in headless Chromium through playwright-core; see
# browser_test.mjs. Needs no GL. Skipped (exit 77, with the reason) when Chromium, node or
# scripts/webgl/node_modules (toyrun's one browser package; scripts/install-deps.sh runs npm ci
# there) is missing.
add_test(NAME review/browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:toyrun>
                 ${CMAKE_BINARY_DIR}/artifacts/review-browser)
set_tests_properties(review/browser PROPERTIES LABELS "browser;cli" TIMEOUT 120
                     SKIP_RETURN_CODE 77)
