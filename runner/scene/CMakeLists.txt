# scene: scenes and their passes (.glsl files and shadertoy.com JSON exports), uniforms, pass
# names, frame memory, built-in assets, and the compile pipeline every pass goes through.
toyrun_library(scene
  SOURCES src/builtin_assets.cpp src/compile_pipeline.cpp src/frame_memory.cpp
          src/media_lookup.cpp src/media_presets.cpp src/pass_output.cpp src/scene.cpp
          src/scene_json.cpp src/uniforms.cpp
  PUBLIC toyrun_webgl toyrun_image
  PRIVATE nlohmann_json::nlohmann_json
  TESTS src/frame_memory_test.cpp src/media_lookup_test.cpp src/pass_output_test.cpp src/perturb_test.cpp
        src/scene_json_test.cpp src/scene_test.cpp src/uniforms_test.cpp)
