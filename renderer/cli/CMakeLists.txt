# cli/: the commands of the ndrender executable (CLI11). Not a layer others use: the executable's
# own, and the CLI tests'.
add_library(ndrender_cli STATIC
  bhattacharyya_command.cpp
  check_command.cpp
  compare_command.cpp
  experiment_command.cpp
  export_command.cpp
  frames_command.cpp
  interp_gaussian_command.cpp
  interp_rotation_command.cpp
  message.cpp
  number_option.cpp
  parse_error_message.cpp
  preview_command.cpp
  render_command.cpp
  scene_warnings.cpp)
target_link_libraries(ndrender_cli
  PUBLIC ndrender::render ndrender::compare ndrender::export ndrender::experiment CLI11::CLI11
  PRIVATE ndrender::overlay ndrender::vector ndrender_preview ndrender_warnings)
