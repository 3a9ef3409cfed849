# The committed shadertoy.com exports of the course (shaders/export/NAME.json, label export):
# each must be what `toyrun export` writes now, and every course scene must be listed in
# shaders/export/scenes.txt (scripts/export-course.sh --check). No GL: export runs glslang only.
add_test(NAME export/course_up_to_date
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/export-course.sh --check $<TARGET_FILE:toyrun>)
set_tests_properties(export/course_up_to_date PROPERTIES LABELS "export;cli" TIMEOUT 120)
