# render: the use cases the front ends call: render specs and jobs (frames to files), input
# timelines, shader info, contact sheets, sound, scene export.
toyrun_library(render
  SOURCES src/compile_plan.cpp src/contact_sheet.cpp src/input_timeline.cpp src/render_job.cpp src/scene_export.cpp
          src/shader_info.cpp src/sound.cpp
  PUBLIC toyrun_gl toyrun_media
  PRIVATE nlohmann_json::nlohmann_json
  TESTS src/contact_sheet_test.cpp src/input_timeline_test.cpp src/render_job_test.cpp
        src/scene_export_test.cpp src/shader_info_test.cpp src/sound_test.cpp)
