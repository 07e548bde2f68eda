# The one-line contract of the command line: every error, the command line parser's
# (CLI11's) included, is exactly one line "ndrender: error: …" on stderr with exit 2, and a value
# echoed into it cannot start a second line; --help and --version still print to stdout, exit 0.
# PASS regexes write '.' for a literal [ or ] (CMake does not split lists inside brackets).
set(_scene tests/golden/tesseract_trail/scene.json)
set(_g ${NDRENDER_SOURCE_DIR}/tests/cli/data/gaussian)

# CLI11's own errors, one of each kind, re-emitted as one line.
# A missing or misspelt command is named, with the nearest command and the choices (CLI11 itself
# says only "A subcommand is required"; cli/parse_error_message.h).
ndrender_add_one_line_test(OneLineNoSubcommand EXIT_CODE 2
  PASS "^ndrender: error: a command is required. expected one of interp, [a-z, ]*experiment\n\\[exit 2\\]\n$" ARGS)
ndrender_add_one_line_test(OneLineUnknownSubcommand EXIT_CODE 2
  PASS "^ndrender: error: unknown command \"rendr\" .did you mean \"render\"... expected one of interp, [a-z, ]*\n\\[exit 2\\]\n$"
  ARGS rendr ${_scene})
ndrender_add_one_line_test(OneLineUnknownSubcommandWithoutNeighbour EXIT_CODE 2
  PASS "^ndrender: error: unknown command \"zzzzzz\". expected one of interp, [a-z, ]*\n\\[exit 2\\]\n$"
  ARGS zzzzzz)
ndrender_add_one_line_test(OneLineUnknownOption EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*not expected: --bogus\n" ARGS render ${_scene} --bogus)
ndrender_add_one_line_test(OneLineMissingRequiredOption EXIT_CODE 2
  PASS "^ndrender: error: --at is required\n"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json)
ndrender_add_one_line_test(OneLineMissingPositional EXIT_CODE 2
  PASS "^ndrender: error: scene is required\n" ARGS check)
ndrender_add_one_line_test(OneLineOptionWithoutValue EXIT_CODE 2
  PASS "^ndrender: error: --width: 1 required INT missing\n" ARGS render ${_scene} --width)
ndrender_add_one_line_test(OneLineNotAMember EXIT_CODE 2
  PASS "^ndrender: error: --format: gif not in {png,exr,svg,pdf}\n" ARGS render ${_scene} --format gif)
ndrender_add_one_line_test(OneLineExcludedOptions EXIT_CODE 2
  PASS "^ndrender: error: --to excludes --keys\n"
  ARGS interp rotation --keys tests/cli/data/rotation/keys3.json --to tests/cli/data/rotation/identity3.txt --at 0.5)
ndrender_add_one_line_test(OneLineSubcommandOfSubcommandRequired EXIT_CODE 2
  PASS "^ndrender: error: export needs a command. expected one of gltf, html, pov, off\n" ARGS export)
ndrender_add_one_line_test(OneLineMisspeltSubcommandOfSubcommand EXIT_CODE 2
  PASS "^ndrender: error: unknown command \"gltg\" .did you mean \"gltf\"... expected one of gltf, html, pov, off\n"
  ARGS export gltg ${_scene})
# An option or argument given as "" is refused by name, before any command runs (CLI11 would pass
# it on, and a command would read it as "not given": --frames "" rendered every frame). An empty
# argument cannot pass through a CMake list, so a shell gives it.
foreach(_case "Frames;render ${_scene} --frames;--frames is empty. expected a value .Frame range"
              "Shard;frames ${_scene} --shard;--shard is empty. expected a value"
              "Output;export gltf ${_scene} -o;--output is empty. expected a value"
              "Scene;check;scene is empty. expected a value .The scene file")
  list(GET _case 0 _name)
  list(GET _case 1 _args)
  list(GET _case 2 _pass)
  add_test(NAME OneLineEmptyValue${_name}
    COMMAND sh -c "\"$0\" \"$1\" \"$2\" ${_args} ''"
            ${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh 2 $<TARGET_FILE:ndrender>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(OneLineEmptyValue${_name} PROPERTIES
    PASS_REGULAR_EXPRESSION "^ndrender: error: ${_pass}[^\n]*\n.exit 2.\n$")
endforeach()
# A newline and an escape sequence in an argument are echoed escaped, on the one line.
string(ASCII 27 _esc)
ndrender_add_one_line_test(OneLineEscapesAnEchoedArgument EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*not expected: x\\\\nndrender: error: forged\\\\x1b.31m\n"
  ARGS render ${_scene} "x\nndrender: error: forged${_esc}[31m")
ndrender_add_one_line_test(OneLineEscapesAnEchoedOptionValue EXIT_CODE 2
  PASS "^ndrender: error: --at is \"1\\\\nndrender: error: forged\". expected a finite number\n"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json "--at=1\nndrender: error: forged")
# The library's own errors take the same path.
ndrender_add_one_line_test(OneLineInputError EXIT_CODE 2
  PASS "^ndrender: error: no/such\\.json: " ARGS check no/such.json)

# --help and --version are not errors: stdout, exit 0, for the program and for a subcommand.
add_test(NAME OneLineHelpGoesToStdout
  COMMAND sh -c "\"$0\" render --help 2>/dev/null | head -n 1; \"$0\" --help >/dev/null 2>&1; echo exit=$?; \"$0\" --version 2>/dev/null"
          $<TARGET_FILE:ndrender>)
set_tests_properties(OneLineHelpGoesToStdout PROPERTIES
  PASS_REGULAR_EXPRESSION "^Render a scene's frames to PNG, EXR, SVG or PDF files\nexit=0\nndrender 0\\.1\\.0\n$")
