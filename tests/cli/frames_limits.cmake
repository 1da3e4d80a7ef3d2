# quatframe frames on hostile files (issue 26): nesting refused before the parser, a deep chain and
# its tree, a repeated sample time naming both lines, control characters in names escaped, and
# the not-unit error without the hint of options that frames does not have. (A regex here holds no
# unbalanced '[': CMake would not split the argument list inside it.) The files are
# written here, at configure time, into the build tree.
set(FL ${CMAKE_CURRENT_BINARY_DIR}/frames_limits)
file(MAKE_DIRECTORY ${FL})

string(REPEAT "x." 100000 _dots)
file(WRITE ${FL}/dotted.toml "[frames.A]\n${_dots}x = 1\n")
cli_test(frames_limits_dotted_key RC 1
  ERR "^quatframe: [^\n]*dotted.toml:2: nested deeper than 128 levels [^\n]*refused before parsing\n$"
  ARGS frames ${FL}/dotted.toml)

set(_chain "[frames.f0]\n")
foreach(i RANGE 1 40)
  math(EXPR _up "${i} - 1")
  string(APPEND _chain "[frames.f${i}]\nparent = \"f${_up}\"\n")
endforeach()
file(WRITE ${FL}/chain.toml "${_chain}")
string(REPEAT " " 64 _indent)
cli_test(frames_limits_deep_tree RC 0 OUT "\n${_indent}f32  \\(in f31\\)\n${_indent}\\[depth 33\\] f33  \\(in f32\\)\n(.|\n)*\\[depth 40\\] f40  \\(in f39\\)\n$"
  ARGS frames ${FL}/chain.toml)

file(WRITE ${FL}/repeated_time.toml "[frames.world]\n[frames.robot]\nparent = \"world\"\n[[frames.robot.samples]]\ntime = 3\n[[frames.robot.samples]]\ntime = 1\n[[frames.robot.samples]]\ntime = 3.0\n")
cli_test(frames_limits_repeated_time RC 1
  ERR "^quatframe: [^\n]*repeated_time.toml:9: frames.robot.samples\\[2\\].time: time 3 is given twice, on lines 5 and 9 \\(samples\\[0\\] and samples\\[2\\]\\): each sample needs its own time\n$"
  ARGS frames ${FL}/repeated_time.toml)

file(WRITE ${FL}/control.toml "[frames.world]\n[frames.\"a\\u001b[31mred\"]\nparent = \"world\"\n[frames.\"b\\u0000\\u0085\"]\nparent = \"a\\u001b[31mred\"\n")
cli_test(frames_limits_control_names RC 0
  OUT "^world\n  a\\\\x1b.31mred  \\(in world\\)\n    b\\\\0\\\\xc2\\\\x85  \\(in a\\\\x1b.31mred\\)\n$"
  ARGS frames ${FL}/control.toml)
cli_test(frames_limits_control_names_json RC 0
  OUT "\"name\":\"a\\\\u001b.31mred\".*\"name\":\"b\\\\u0000\\\\u0085\""
  ARGS frames ${FL}/control.toml --json)

file(WRITE ${FL}/not_unit.toml "[frames.A]\n[frames.B]\nparent = \"A\"\nquat = [1, 1, 0, 0]\n")
cli_test(frames_limits_not_unit_no_foreign_hint RC 1
  ERR "^quatframe: [^\n]*not_unit.toml:4: frames.B.quat: [^\n;]*norm is 1.4142135623730951[^\n;]*\n$"
  ARGS frames ${FL}/not_unit.toml)

# frames checks its --gimbal-tolerance with the tool's one tolerance rule (NaN once switched the check off).
cli_test(frames_limits_gimbal_tolerance_nan RC 2 ERR "^quatframe: --gimbal-tolerance: takes a finite number >= 0, got 'nan'\n$"
  ARGS frames ${SEED} --gimbal-tolerance nan)

# The pictures of such a file are valid XML (XML 1.0 cannot hold ESC or NUL even as a character
# reference): the names are drawn escaped, as the tree printout writes them.
foreach(_kind tree frames)
  add_test(NAME cli.frames_limits_control_names_draw_${_kind} COMMAND sh -c
    "'${QF}' draw ${_kind} '${FL}/control.toml' -o '${FL}/control_${_kind}.svg' && xmllint --noout '${FL}/control_${_kind}.svg' && grep -c 'a.x1b.31mred' '${FL}/control_${_kind}.svg'; echo rc=$?")
  set_tests_properties(cli.frames_limits_control_names_draw_${_kind} PROPERTIES PASS_REGULAR_EXPRESSION "^[1-9][0-9]*\nrc=0\n$")
endforeach()
