ndrender_add_gtest(scene_tests
  plane_rotation_test.cpp
  scene_loader_test.cpp
  scene_errors_test.cpp
  bad_scene_test.cpp
  scene_schema_test.cpp
  scene_key_table_test.cpp
  motion_scene_test.cpp
  color_map_test.cpp
  off_colors_scene_test.cpp
  scene_limits_test.cpp
  pixel_scale_test.cpp
  point_data_style_test.cpp
  tour_scene_test.cpp
  cost_model_corpus_test.cpp)

# Every scene in scenes/ passes scenes/scene.schema.json (Debian's python3-jsonschema), and every
# bad scene marked "// schema: reject" fails it, so the schema is shown to reject things too.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  file(GLOB NDRENDER_BAD_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.json)
  set(NDRENDER_SCHEMA_REJECTS)
  foreach(f ${NDRENDER_BAD_SCENES})
    file(STRINGS ${f} marker REGEX "^// schema: reject")
    if(marker)
      list(APPEND NDRENDER_SCHEMA_REJECTS ${f})
    endif()
  endforeach()
  add_test(NAME SceneSchema.EveryScenePassesAndMarkedBadScenesFail
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                   ${PROJECT_SOURCE_DIR}/scenes/scene.schema.json ${PROJECT_SOURCE_DIR}/scenes
                   --reject ${NDRENDER_SCHEMA_REJECTS})
  set_tests_properties(SceneSchema.EveryScenePassesAndMarkedBadScenesFail PROPERTIES
                       PASS_REGULAR_EXPRESSION " 0 problems")
endif()
