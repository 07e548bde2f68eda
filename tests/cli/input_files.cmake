# An OFF or point file that is not a regular file is named for what it is (a FIFO, a device, a
# folder), never "cannot find" (core/input_file.h input_file_problem), and nothing blocks on the
# FIFO; a missing one still says "cannot find".
set(_inputs ${PROJECT_BINARY_DIR}/test_output/cli/input_files)
add_test(NAME CliInputFileKinds
  COMMAND sh -c "rm -rf '${_inputs}'; mkdir -p '${_inputs}/data.off' && mkfifo '${_inputs}/pipe.off' && \
for f in pipe.off data.off /dev/zero missing.off; do \
printf '{\"dim\": 3, \"objects\": [{\"shape\": {\"type\": \"off\", \"file\": \"%s\"}}]}' \"$f\" > '${_inputs}/s.json'; \
timeout 10 \"$0\" check '${_inputs}/s.json' 2>&1 | sed 's|^[^ ]* [^ ]* [^ ]*: /objects/0/shape/file: ||'; done"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliInputFileKinds PROPERTIES PASS_REGULAR_EXPRESSION
  "^the OFF file 'pipe\\.off' \\(looked for '[^']*/pipe\\.off'\\) is a FIFO, not a regular file. expected a file\nthe OFF file 'data\\.off' \\(looked for '[^']*/data\\.off'\\) is a folder. expected a file\nthe OFF file '/dev/zero' is a device, not a regular file. expected a file\ncannot find the OFF file 'missing\\.off' \\(looked for '[^']*/missing\\.off'\\). expected an existing file, relative to the scene file's folder\n$")
