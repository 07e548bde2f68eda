# LaTeX in overlay text and font families (scenes/README.md, Mathematics in text): a LaTeX error, a
# refused primitive, a missing LaTeX and an unknown font are each one line and exit 2; with
# "latex": false no LaTeX is needed. The typeset texts are cached in the test's own folder.
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/latex)
set(_data ${PROJECT_SOURCE_DIR}/tests/cli/data/latex)
set(_cache NDRENDER_CACHE_DIR=${_out}/cache)

ndrender_add_one_line_test(CliLatexErrorIsOneLine EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*error\\.json:5:[0-9]+: /overlay/title: the title \"\\$\\\\notamacro x\\$\": LaTeX stops with \"! Undefined control sequence\\.\" after \"\\$\\\\notamacro\"; expected LaTeX that typesets\n\\[exit 2\\]"
  ARGS render ${_data}/error.json --frame 0 -o ${_out}/error.png)
ndrender_add_one_line_test(CliLatexErrorInCheck EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*/overlay/title: [^\n]*! Undefined control sequence"
  ARGS check ${_data}/error.json)
ndrender_add_one_line_test(CliLatexRefusesInput EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*forbidden\\.json:5:[0-9]+: /objects/0/labels/0/text: the label \"\\$\\\\input{/etc/passwd}\\$\" uses \\\\input, which LaTeX text here may not \\(it names \"input\"\\); expected LaTeX that only typesets"
  ARGS check ${_data}/forbidden.json)
ndrender_add_one_line_test(CliFontUnknownIsOneLine EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*font_unknown\\.json:5:[0-9]+: /overlay/font: the font family \"NoSuchFont\" is not installed"
  ARGS render ${_data}/font_unknown.json --frame 0 -o ${_out}/font.png)
set_tests_properties(CliLatexErrorIsOneLine CliLatexErrorInCheck PROPERTIES ENVIRONMENT ${_cache})

# No latex on PATH: a folder with only what expect_one_line.sh needs (and dvisvgm), so that the
# error names texlive-latex-base.
set(_bin ${_out}/no_latex_bin)
set(_links "mkdir -p '${_bin}' && for t in bash mktemp cat rm dvisvgm; do ln -sf \"$(command -v $t)\" '${_bin}'/$t; done")
add_test(NAME CliLatexMissingIsOneLine
  COMMAND sh -c "${_links} && PATH='${_bin}' '${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh' 2 \"$0\" check '${_data}/label.json'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliLatexMissingIsOneLine PROPERTIES ENVIRONMENT "NDRENDER_CACHE_DIR=${_out}/empty_cache"
  PASS_REGULAR_EXPRESSION "^ndrender: error: [^\n]*label\\.json:6:[0-9]+: /objects/0/labels/0/text: the label \"[^\n]*\" is LaTeX, but latex \\(Debian package texlive-latex-base\\) is not on PATH; expected texlive-latex-base and dvisvgm installed, or \"latex\": false in \"overlay\"\n\\[exit 2\\]")
add_test(NAME CliLatexOffNeedsNoLatex
  COMMAND sh -c "${_links} && PATH='${_bin}' \"$0\" render '${_data}/label_off.json' --frame 0 -o '${_out}/off.png'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliLatexOffNeedsNoLatex PROPERTIES PASS_REGULAR_EXPRESSION "^wrote [^\n]*off\\.png")
