# The command-line tool, run as a user runs it. Each test: arguments, the expected exit code,
# regexes for stdout / stderr. NAME RC [STDIN file] [OUT regex] [ERR regex] [EXACT file] ARGS ...
set(QF $<TARGET_FILE:quatframe_tool>)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(cli_test name)
  cmake_parse_arguments(T "" "RC;STDIN;OUT;ERR;EXACT" "ARGS" ${ARGN})
  set(defs -DEXPECT_RC=${T_RC})
  if(T_STDIN)
    list(APPEND defs -DSTDIN_FILE=${DATA}/${T_STDIN})
  endif()
  if(DEFINED T_OUT)
    list(APPEND defs "-DSTDOUT_REGEX=${T_OUT}")
  endif()
  if(DEFINED T_ERR)
    list(APPEND defs "-DSTDERR_REGEX=${T_ERR}")
  endif()
  if(T_EXACT)
    list(APPEND defs -DSTDOUT_EXACT_FILE=${DATA}/${T_EXACT})
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake -- ${QF} ${T_ARGS})
endfunction()

# A value whose exact answer is 0, computed to rounding: 0, or at most ~1e-16 (the tool computes in
# long double and the input √2/2 is itself rounded to double).
set(ZERO "(0|0.0|-?[1-9](\\.[0-9]+)?e-(1[6-9]|2[0-9]))")

# --help and --version
cli_test(help RC 0 OUT "convert" ARGS --help)
cli_test(convert_help RC 0 OUT "axis-angle" ARGS convert --help)
cli_test(version RC 0 OUT "^quatframe ${PROJECT_VERSION}\n$" ARGS --version)
cli_test(no_subcommand RC nonzero ERR "^quatframe: " ARGS)

# The main job: the seed's worked example, every line of it compared.
cli_test(example RC 0 EXACT example.txt ARGS example)
cli_test(example_json RC 0 OUT "\"q_B_C\": \\[\n +0.5,\n +-0.5,\n +-0.5,\n +0.5\n +\\]" ARGS example --json)
cli_test(example_json_gimbal RC 0 OUT "\"gimbal_lock\": true" ARGS example --json)

# The issue's acceptance line: ^B_C q from the seed's ⑤, and the reverse reports the lock.
cli_test(euler_to_quat_seed RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$"
  ARGS convert --from euler --seq zyx --intrinsic --degrees --to quat -- -90 90 0)
cli_test(euler_to_quat_seed_no_dashes RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$"
  ARGS convert --from euler --seq zyx --intrinsic --degrees --to quat -90 90 0)
cli_test(quat_to_euler_gimbal RC 0 OUT "^-90 90 0  # gimbal lock"
  ARGS convert --from quat --to euler --seq zyx --intrinsic --degrees -- 0.5 -0.5 -0.5 0.5)
cli_test(quat_to_euler_gimbal_json RC 0
  OUT "^\\{\"euler\":\\{\"angles\":\\[-90.0,90.0,0.0\\],\"gimbal_lock\":true,\"intrinsic\":true,\"lock_distance\":0.0,\"seq\":\"zyx\"\\}\\}\n$"
  ARGS convert --from quat --to euler --seq zyx --intrinsic --degrees --json -- 0.5 -0.5 -0.5 0.5)
cli_test(euler_extrinsic RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$"
  ARGS convert --from euler --seq xyz --extrinsic --degrees --to quat -- 0 90 -90)

# Each format, with the seed's values (B = A turned 90° about z; ^A_B q = (√2/2, 0, 0, −√2/2)).
cli_test(axis_angle_to_quat RC 0 OUT "^0.7071067811865476 0 0 -0.7071067811865476\n$"
  ARGS convert --from axis-angle --to quat --degrees 0 0 1 90)
cli_test(quat_to_axis_angle RC 0 OUT "^0 0 1 90\n$"
  ARGS convert --from quat --to axis-angle --degrees 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(matrix_to_quat RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$" ARGS convert --from matrix --to quat -- 0 0 -1 1 0 0 0 -1 0)
cli_test(quat_to_matrix RC 0 OUT "^${ZERO} 1 0 -1 ${ZERO} 0 0 0 1\n$"
  ARGS convert --from quat --to matrix 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(quat_to_matrix_json RC 0 OUT "^\\{\"matrix\":\\[\\[${ZERO},1.0,0.0\\],\\[-1.0,${ZERO},0.0\\],\\[0.0,0.0,1.0\\]\\]\\}\n$"
  ARGS convert --from quat --to matrix --json 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(rotvec_to_quat_json RC 0 OUT "^\\{\"quat\":\\[0.7071067811865476,0.0,0.0,-0.7071067811865476\\]\\}\n$"
  ARGS convert --from rotvec --to quat --json --degrees 0 0 90)
cli_test(quat_to_rotvec RC 0 OUT "^0 0 1.5707963267948966\n$"
  ARGS convert --from quat --to rotvec 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(axis_angle_json RC 0 OUT "^\\{\"axis_angle\":\\{\"angle\":90.0,\"axis\":\\[0.0,0.0,1.0\\]\\}\\}\n$"
  ARGS convert --from quat --to axis-angle --degrees --json 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(output_quat_is_canonical RC 0 OUT "^0.5 0.5 0.5 0.5\n$" ARGS convert --from quat --to quat -- -0.5 -0.5 -0.5 -0.5)
cli_test(tiny_rotvec RC 0 OUT "^1 0 0 1e-12\n$" ARGS convert --from rotvec --to axis-angle 1e-12 0 0)
cli_test(commas RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$" ARGS convert --from quat --to quat "0.5,-0.5,-0.5,0.5")

# Streaming: one line out per line in; blank and comment lines pass through.
cli_test(stream RC 0 STDIN stream_ok.txt EXACT stream_ok.out ARGS convert --from euler --seq zyx --intrinsic --degrees --to quat)
# JSON Lines: comment and blank lines are dropped, so that every line parses.
cli_test(stream_json RC 0 STDIN stream_ok.txt OUT "^\\{\"quat\":\\[1.0,0.0,0.0,0.0\\]\\}\n\\{\"quat\":\\[0.5,-0.5,-0.5,0.5\\]\\}\n\\{\"quat\":"
  ARGS convert --from euler --seq zyx --intrinsic --degrees --to quat --json)
# A bad line: its number on stderr, every earlier result already on stdout.
cli_test(stream_bad_line RC nonzero STDIN stream_bad.txt OUT "^1 0 0 0\n0.5 -0.5 -0.5 0.5\n$"
  ERR "^quatframe: line 3: value 2 'zero' is not a number\n$" ARGS convert --from quat --to quat)
cli_test(stream_bad_count RC nonzero STDIN stream_bad_count.txt OUT "^1 0 0 0\n$"
  ERR "^quatframe: line 2: expected 4 values for quat \\(w x y z\\), got 3\n$" ARGS convert --from quat --to quat)
cli_test(stream_bad_rotation RC nonzero STDIN stream_bad_matrix.txt OUT "^1 0 0 0\n$"
  ERR "^quatframe: line 2: matrix has determinant -1: a reflection, not a rotation\n$" ARGS convert --from matrix --to quat)

# Bad input: one line naming the problem, non-zero exit.
cli_test(bad_word RC nonzero ERR "^quatframe: value 3 'abc' is not a number\n$" ARGS convert --from quat --to quat 1 0 abc 0)
cli_test(bad_count RC nonzero ERR "expected 9 values for matrix" ARGS convert --from matrix --to quat 1 0 0 0)
cli_test(bad_nan RC nonzero ERR "^quatframe: value 2 'nan' is not finite\n$" ARGS convert --from quat --to quat 1 nan 0 0)
cli_test(bad_inf RC nonzero ERR "value 4 'inf' is not finite" ARGS convert --from axis-angle --to quat 1 0 0 inf)
cli_test(bad_huge RC nonzero ERR "value 1 '1e99999' is out of range" ARGS convert --from rotvec --to quat 1e99999 0 0)
# Each word is read by one from_chars call from the line; it must end at a separator, '#' or the line's end.
cli_test(bad_plus_minus RC nonzero ERR "^quatframe: value 2 '\\+-1' is not a number\n$" ARGS convert --from quat --to quat -- 0 +-1 0 0)
cli_test(bad_trailing RC nonzero ERR "^quatframe: value 1 '1e999x' is not a number\n$" ARGS convert --from rotvec --to quat 1e999x 0 0)
cli_test(bad_glued RC nonzero ERR "^quatframe: value 1 '0.5.5' is not a number\n$" ARGS convert --from rotvec --to quat 0.5.5 0 0)
cli_test(plus_and_commas RC 0 OUT "^1 0 0 0\n$" ARGS convert --from quat --to quat -- +1 0,0 0)
cli_test(bad_zero_quat RC nonzero ERR "^quatframe: quaternion is zero" ARGS convert --from quat --to matrix 0 0 0 0)
cli_test(bad_nonunit_quat RC nonzero ERR "^quatframe: quaternion norm is 2, not 1" ARGS convert --from quat --to matrix 2 0 0 0)
cli_test(bad_seed_matrix RC nonzero ERR "^quatframe: matrix has determinant -1: a reflection, not a rotation\n$"
  ARGS convert --from matrix --to quat -- 0 0 -1 1 0 0 0 1 0)
cli_test(bad_scaled_matrix RC nonzero ERR "^quatframe: matrix is not orthonormal: max.*; --project takes the nearest rotation\n$"
  ARGS convert --from matrix --to quat 2 0 0 0 2 0 0 0 2)
# unflip: continuous signs (comments pass through); a CSV log's other fields and header names kept.
cli_test(unflip RC 0 STDIN unflip.txt EXACT unflip.out ARGS unflip)
cli_test(unflip_csv RC 0 STDIN unflip.csv EXACT unflip_csv.out ARGS unflip --columns 2-5 --header)
cli_test(unflip_json RC 0 STDIN unflip.txt OUT "^[{]\"flipped\":false,\"quat\":\\[1.0,0.0,0.0,0.0\\][}]\n[{]\"flipped\":true," ARGS unflip --json)
cli_test(unflip_not_quat RC 2 ERR "^quatframe: unflip works on quaternions" ARGS unflip --format matrix)
# rates: B turning about z at 0.5 rad/s on uneven steps, one sample's sign flipped: 0 0 0.5 in B
# at every sample (to rounding), acceleration 0 (to rounding); bad times and too few samples named.
set(HALF "0\\.(5|5000000000000[0-9]*|4999999999999[0-9]*)")
set(TINY "-?([0-9.]+e-1[5-9]|0)")
# (CMake's regular expressions hold at most 9 groups: the five lines are checked in three tests.)
cli_test(rates RC 0 STDIN rates.txt OUT "^0 0 0 ${HALF} 0 0 ${TINY}\n0\\.1 0 0 ${HALF} 0 0 ${TINY}\n" ARGS rates)
cli_test(rates_middle RC 0 STDIN rates.txt OUT "\n0\\.3 0 0 ${HALF} 0 0 ${TINY}\n0\\.35 " ARGS rates)
cli_test(rates_end RC 0 STDIN rates.txt OUT "\n0\\.35 0 0 ${HALF} 0 0 ${TINY}\n0\\.5 0 0 ${HALF} 0 0 ${TINY}\n$" ARGS rates)
cli_test(rates_degrees RC 0 STDIN rates.txt OUT "^0 0 0 28\\.6478897565411[0-9]* " ARGS rates --degrees --in A)
cli_test(rates_json RC 0 STDIN rates.txt OUT "\"angular_velocity\":\\[0.0,0.0,${HALF}\\],\"frame\":\"B\"" ARGS rates --json)
cli_test(rates_bad_time RC 1 STDIN rates_bad.txt ERR "^quatframe: line 3: time 0.1 is not after the one before \\(0.2\\)\n$" ARGS rates)
cli_test(rates_too_few RC 1 STDIN rates_two.txt ERR "^quatframe: rates need at least 3 samples \\(second-order differences\\), got 2\n$" ARGS rates)
cli_test(rates_bad_in RC 2 ERR "^quatframe: --in takes A \\(the reference frame\\) or B" ARGS rates --in body)
# --project: the nearest rotation (SVD) to a scaled or sheared matrix; a mirror is still refused.
cli_test(project_scaled_matrix RC 0 OUT "^1 0 0 0\n$" ARGS convert --from matrix --to quat --project 2 0 0 0 2 0 0 0 2)
cli_test(project_sheared_matrix RC 0 OUT "^0.92387953251128(67|68|7) 0 0 -0.38268343236508(98|99|977)[0-9]*\n$"
  ARGS convert --from matrix --to quat --project 1 2 0 0 1 0 0 0 1)
cli_test(project_matrix4 RC 0 OUT "^1 2 3 0 0 0 1\n$"
  ARGS convert --from matrix4 --to xyz-quat --convention ros --project 3 0 0 1 0 3 0 2 0 0 3 3 0 0 0 1)
cli_test(project_mirror RC nonzero ERR "^quatframe: matrix has determinant -1 .*mirrors a frame"
  ARGS convert --from matrix --to quat --project 1 0 0 0 1 0 0 0 -1)
cli_test(bad_zero_axis RC nonzero ERR "^quatframe: axis is \\(0, 0, 0\\)" ARGS convert --from axis-angle --to quat 0 0 0 1)
cli_test(bad_format RC nonzero ERR "^quatframe: unknown format 'quaternion' for --from" ARGS convert --from quaternion --to quat 1 0 0 0)
cli_test(bad_sequence RC nonzero ERR "^quatframe: unknown Euler sequence 'zzx'"
  ARGS convert --from quat --to euler --seq zzx --intrinsic 1 0 0 0)
cli_test(euler_needs_seq RC nonzero ERR "^quatframe: euler needs --seq" ARGS convert --from quat --to euler --intrinsic 1 0 0 0)
cli_test(euler_needs_frame RC 2 ERR "^quatframe: --seq zyx needs exactly one of --intrinsic or --extrinsic"
  ARGS convert --from quat --to euler --seq zyx 1 0 0 0)
cli_test(euler_both_frames RC nonzero ERR "^quatframe: --intrinsic excludes --extrinsic"
  ARGS convert --from quat --to euler --seq zyx --intrinsic --extrinsic 1 0 0 0)
cli_test(seq_without_euler RC nonzero ERR "apply only to euler" ARGS convert --from quat --to quat --seq zyx 1 0 0 0)
cli_test(missing_to RC nonzero ERR "^quatframe: --to is required" ARGS convert --from quat 1 0 0 0)
cli_test(tolerance_option RC nonzero ERR "norm is 1.00001, not 1 \\(tolerance 1e-09\\)"
  ARGS convert --from quat --to quat --tolerance 1e-9 1.00001 0 0 0)

# Other Euler sequences, MRP and Gibbs, quaternion conventions. Expected digits are scipy's
# (Rotation.from_euler / as_mrp / as_quat, python3-scipy), to 13 significant digits.
cli_test(euler_zxz_extrinsic RC 0 OUT "^0.925416578398[0-9]* -0.171010071662[0-9]* -0.030153689607[0-9]* -0.336824088833[0-9]*\n$"
  ARGS convert --from euler --seq zxz --extrinsic --degrees --to quat 10 20 30)
cli_test(euler_yxy_intrinsic RC 0 OUT "^0.925416578398[0-9]* -0.171010071662[0-9]* -0.336824088833[0-9]* -0.030153689607[0-9]*\n$"
  ARGS convert --from euler --seq yxy --intrinsic --degrees --to quat 10 20 30)
cli_test(rotvec_to_mrp RC 0 OUT "^0.0250731727820[0-9]* -0.0501463455641[0-9]* 0.0752195183462[0-9]*\n$"
  ARGS convert --from rotvec --to mrp 0.1 -0.2 0.3)
cli_test(rotvec_to_gibbs RC 0 OUT "^0.0505916173589[0-9]* -0.101183234717[0-9]* 0.151774852076[0-9]*\n$"
  ARGS convert --from rotvec --to gibbs 0.1 -0.2 0.3)
cli_test(gibbs_json RC 0 OUT "^\\{\"gibbs\":\\[0.0,0.0,1.0\\]\\}\n$" ARGS convert --from axis-angle --degrees --to gibbs --json 0 0 1 90)
cli_test(mrp_to_quat RC 0 OUT "^0.707106781186547[56] 0 0 -0.707106781186547[56]\n$"
  ARGS convert --from mrp --to quat 0 0 0.41421356237309503)
cli_test(gibbs_half_turn RC nonzero ERR "^quatframe: Gibbs vector is infinite for a 180° turn" ARGS convert --from quat --to gibbs 0 1 0 0)
cli_test(scipy_quat_in RC 0 OUT "^0.(1|0999999999999999[0-9]*) -0.(2|1999999999999999[0-9]*) 0.(3|2999999999999999[0-9]*|3000000000000000[0-9]*)\n$" ARGS convert --from quat --active --scalar-last --to rotvec
  0.049708843324859475 -0.09941768664971895 0.14912652997457843 0.9825509821552589)
cli_test(scipy_quat_out RC 0 OUT "^0.04970884332485[0-9]* -0.0994176866497[0-9]* 0.1491265299745[0-9]* 0.982550982155[0-9]*\n$"
  ARGS convert --from rotvec --to quat --active --scalar-last 0.1 -0.2 0.3)
cli_test(active_both_sides RC 0 OUT "^0.5 0.5 0.5 0.5\n$" ARGS convert --from quat --active --to quat 0.5 0.5 0.5 0.5)
cli_test(active_json RC 0 OUT "^\\{\"active\":true,\"order\":\"wxyz\",\"quat\":\\[0.7071067811865476,0.0,0.0,0.7071067811865476\\]\\}\n$"
  ARGS convert --from axis-angle --degrees --to quat --active --json 0 0 1 90)
cli_test(jpl RC 0 OUT "^0 0 0.7071067811865476 0.7071067811865476\n$" ARGS convert --from axis-angle --degrees --to quat --jpl 0 0 1 90)
cli_test(jpl_excludes_active RC nonzero ERR "^quatframe: --(jpl excludes --active|active excludes --jpl)" ARGS convert --from quat --to quat --jpl --active 1 0 0 0)
cli_test(active_needs_quat RC nonzero ERR "apply only to quat" ARGS convert --from matrix --to euler --active --seq zyx --intrinsic 1 0 0 0 1 0 0 0 1)

# quatframe frames: the seed's frames file, and a robot with origins and a moving base.
set(SEED ${PROJECT_SOURCE_DIR}/examples/frames/seed.toml)
set(ROBOT ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml)
cli_test(frames_tree RC 0 OUT "^A\n  B  \\(in A\\)\n  C  \\(in A\\)\n$" ARGS frames ${SEED})
# (no unbalanced [ in a CMake argument: it would swallow the list separators after it)
cli_test(frames_tree_json RC 0 OUT "^\\{\"frames\":.\\{\"moving\":false,\"name\":\"A\",\"parent\":null\\}," ARGS frames ${SEED} --json)
cli_test(frames_vector_seed RC 0 OUT "^0 -1 0\n$" ARGS frames ${SEED} --from A --to B --vector 1 0 0)
cli_test(frames_vector_a_in_c RC 0 OUT "^0 0 1\n$" ARGS frames ${SEED} --from A --to C --vector 1 0 0)
cli_test(frames_vector_b_in_c RC 0 OUT "^0 1 0\n$" ARGS frames ${SEED} --from B --to C --vector 1 0 0)
cli_test(frames_vector_json RC 0 OUT "^\\{\"vector\":\\[${ZERO},-1.0,0.0\\]\\}\n$" ARGS frames ${SEED} --from A --to B --vector 1 0 0 --json)
cli_test(frames_vectors_stdin RC 0 STDIN vectors.txt OUT "^0 -1 0\n# comment\n1 0 0\n0 0 1\n$" ARGS frames ${SEED} --from A --to B --vector)
cli_test(frames_vectors_bad_line RC nonzero STDIN vectors_bad.txt OUT "^0 -1 0\n$"
  ERR "^quatframe: line 2: value 3 'x' is not a number\n$" ARGS frames ${SEED} --from A --to B --vector)
cli_test(frames_transform_seed RC 0
  OUT "B from C: carries C coordinates to B.*quat \\(w x y z\\): 0.5 0.5 0.5 -0.5\n.*euler zyx intrinsic \\(degrees\\): 90 0 -90\n"
  ARGS frames ${SEED} --from C --to B --degrees)
cli_test(frames_transform_gimbal RC 0 OUT "euler zyx intrinsic \\(degrees\\): -90 90 0  # gimbal lock"
  ARGS frames ${SEED} --from B --to C --degrees)
cli_test(frames_transform_json RC 0 OUT "\"quat\":\\[0.5,-0.5,-0.5,0.5\\]" ARGS frames ${SEED} --from B --to C --json)
cli_test(frames_relative_seed RC 0 OUT "^B is A turned by 90° about\n  -1 0 0 in C\n  0 0 1 in A\n$"
  ARGS frames ${SEED} --relative A B --global C --degrees)
cli_test(frames_relative_json RC 0 OUT "\"angle\":90.0,.*\"axis_in_from\":\\[0.0,0.0,1.0\\]"
  ARGS frames ${SEED} --relative A B --global C --degrees --json)
# Robot: at t = 10 the base has turned 90° and moved to (2, 0, 0); the camera sits at (0.2, 0, 0.5) on it.
cli_test(frames_point_moving RC 0 OUT "^2 0.2 0.5\n$" ARGS frames ${ROBOT} --from camera --to world --point 0 0 0 --time 10)
cli_test(frames_point_interpolated RC 0 OUT "^1.14142135623730[0-9]* 0.14142135623730[0-9]* 0.5\n$"
  ARGS frames ${ROBOT} --from camera --to world --point 0 0 0 --time 5)
cli_test(frames_direction_not_translated RC 0 OUT "^0 1 0\n$" ARGS frames ${ROBOT} --from imu --to world --vector 1 0 0 --time 10)
cli_test(frames_point_static_path RC 0 OUT "^1.066025403784438[0-9]* 0 -0.1\n$"
  ARGS frames ${ROBOT} --from camera --to imu --point 1 0 0)
cli_test(frames_needs_time RC nonzero ERR "^quatframe: frame 'base' moves: the lookup needs a time\n$"
  ARGS frames ${ROBOT} --from camera --to world)
cli_test(frames_out_of_range RC nonzero ERR "^quatframe: time 11 is outside the data of frame 'base': \\[0, 10\\]\n$"
  ARGS frames ${ROBOT} --from camera --to world --time 11)
cli_test(frames_extrapolate RC 0 OUT "^2.1687131069919[0-9]* 0.1975376681190[0-9]* 0.5\n$"
  ARGS frames ${ROBOT} --from camera --to world --time 11 --extrapolate --point 0 0 0)
cli_test(frames_unknown_frame RC nonzero ERR "^quatframe: unknown frame 'Z' \\(known: A B C\\)\n$" ARGS frames ${SEED} --from A --to Z)
cli_test(frames_bad_file RC nonzero ERR "bad_quat.toml:4: frames.B.quat: quaternion norm is 1.4142135623730951, not 1"
  ARGS frames ${DATA}/bad_quat.toml)
cli_test(frames_cycle RC nonzero ERR "cycle.toml:2: frames.B.parent: cycle: B -> C -> B\n$" ARGS frames ${DATA}/cycle.toml)
cli_test(frames_missing_file RC nonzero ERR "^quatframe: /nonexistent.toml:0: cannot open the file\n$" ARGS frames /nonexistent.toml)
cli_test(frames_vector_count RC nonzero ERR "--vector takes 3 numbers" ARGS frames ${SEED} --from A --to B --vector 1 0)
cli_test(frames_vector_needs_from RC nonzero ERR "--vector and --point need --from and --to" ARGS frames ${SEED} --vector 1 0 0)
cli_test(frames_relative_needs_global RC nonzero ERR "needs --global" ARGS frames ${SEED} --relative A B)

# --keep-going: a marker line per bad line keeps output aligned with input; exit 1 at the end.
cli_test(keep_going RC 1 STDIN keep_going.txt
  OUT "^0 0 0\n# error: line 2: value 2 'x' is not a number\n\n# error: line 4: quaternion is zero: \\(0, 0, 0, 0\\) is no rotation\n-3.141592653589793 0 0\n$"
  ERR "quatframe: line 2: .*\nquatframe: line 4: .*\nquatframe: 2 bad lines\n$" ARGS convert --from quat --to rotvec --keep-going)
cli_test(keep_going_json RC 1 STDIN keep_going.txt
  OUT "^\\{\"rotvec\":.0.0,0.0,0.0.\\}\n\\{\"error\":\"line 2: value 2 'x' is not a number\"\\}\n\\{\"error\":\"line 4: "
  ARGS convert --from quat --to rotvec --keep-going --json)
cli_test(fast_double RC 0 OUT "^0.5[0-9]* -0.[45][0-9]* -0.[45][0-9]* 0.[45][0-9]*\n$"
  ARGS convert --fast --from euler --seq zyx --intrinsic --degrees --to quat -- -90 90 0)

# slerp, mean, align (issue 6): hand-solved values; scipy's are checked in tests/calculus_test.cpp.
cli_test(slerp_half RC 0 OUT "^0.9238795325112867 0 0 0.3826834323650898\n$"
  ARGS slerp --t 0.5 -- 1 0 0 0 0.7071067811865476 0 0 0.7071067811865476)
cli_test(slerp_shorter_arc RC 0 OUT "^0.9238795325112867 0 0 0.3826834323650898\n$"
  ARGS slerp --t 0.5 -- 1 0 0 0 -0.7071067811865476 0 0 -0.7071067811865476)
cli_test(slerp_json RC 0 OUT "^\\{\"quat\":\\[0.7071067811865476,0.0,0.0,0.7071067811865476\\],\"t\":0.5\\}\n$"
  ARGS slerp --t 0.5 --json -- 1 0 0 0 0 0 0 1)
cli_test(slerp_count RC 1 ERR "^quatframe: slerp takes two rotations, 8 numbers \\(4 each: quat \\(w x y z\\)\\), got 7\n$"
  ARGS slerp --t 0.5 -- 1 0 0 0 1 0 0)
cli_test(slerp_not_unit RC nonzero ERR "^quatframe: second rotation: quaternion norm is 2, not 1"
  ARGS slerp --t 0.5 -- 1 0 0 0 2 0 0 0)
cli_test(slerp_needs_t RC nonzero ERR "--t is required" ARGS slerp -- 1 0 0 0 1 0 0 0)
cli_test(mean_file RC 0 STDIN mean.txt OUT "^0.955790655322597[0-9]* 0 0 0.294047994718548[0-9]*\n$" ARGS mean)
cli_test(mean_json RC 0 STDIN mean.txt
  OUT "^\\{\"count\":2,\"method\":\"chordal\",\"quat\":\\[0.955790655322597[0-9]*,0.0,0.0,0.294047994718548[0-9]*\\],\"total_weight\":4.0\\}\n$"
  ARGS mean --json)
# The geodesic mean of the two is the weighted mean angle: 45° · 3/4 about z.
cli_test(mean_geodesic RC 0 STDIN mean.txt OUT "^0.956940335732208[0-9]* 0 0 0.290284677254462[0-9]*\n$" ARGS mean --geodesic)
cli_test(mean_bad_line RC nonzero STDIN mean_bad.txt OUT "^$"
  ERR "^quatframe: line 3: expected 4 numbers \\(quat \\(w x y z\\)\\) or 5 \\(with a weight\\), got 3\n$" ARGS mean)
cli_test(mean_bad_weight RC nonzero STDIN mean_bad_weight.txt ERR "^quatframe: line 2: weight -2 is not a finite number" ARGS mean)
cli_test(mean_empty RC nonzero ERR "^quatframe: no rotations to average on standard input\n$" ARGS mean)
cli_test(align_file RC 0 STDIN align.txt OUT "^0.7071067811865476 0 0 0.7071067811865476\n# rssd ${ZERO}\n$" ARGS align)
cli_test(align_json RC 0 STDIN align.txt
  OUT "^\\{\"count\":3,\"covariance\":\\[\\[0.3333333333333333,0.0,0.0\\],\\[0.0,0.3333333333333333,0.0\\],\\[0.0,0.0,0.5\\]\\],\"quat\":\\[0.7071067811865476,0.0,0.0,0.7071067811865476\\],\"rssd\":${ZERO},\"unique\":true\\}\n$"
  ARGS align --json)
cli_test(align_antiparallel RC 0 STDIN align_one.txt OUT "^0 0 0 1\n# rssd 0\n# not unique: " ARGS align)
cli_test(align_bad_line RC nonzero STDIN align_bad.txt OUT "^$"
  ERR "^quatframe: line 3: expected 6 numbers \\(xA yA zA xB yB zB\\) or 7 \\(xA yA zA xB yB zB weight\\), got 5\n$" ARGS align)
# Through a pipe, as a shell user runs them.
add_test(NAME cli.mean_pipe COMMAND sh -c "cat '${DATA}/mean.txt' | '${QF}' mean")
set_tests_properties(cli.mean_pipe PROPERTIES PASS_REGULAR_EXPRESSION "^0.955790655322597[0-9]* 0 0 0.294047994718548[0-9]*\n$")
add_test(NAME cli.align_pipe COMMAND sh -c "grep -v '^#' '${DATA}/align.txt' | '${QF}' align --json")
set_tests_properties(cli.align_pipe PROPERTIES PASS_REGULAR_EXPRESSION "\"quat\":\\[0.7071067811865476,0.0,0.0,0.7071067811865476\\]")

# ---- Wrong without a word, before (each of these failed on the tool as it was) ----
# A failed write is an error: /dev/full, and a file size limit (ulimit -f 4: 4096 bytes).
foreach(cmd "convert --from quat --to rotvec -- 1 0 0 0" "example" "frames ${SEED} --from A --to B"
            "slerp --t 0.5 -- 1 0 0 0 0 0 0 1" "inverse -- 1 0 0 0")
  string(REGEX REPLACE "[^a-z]+" "_" tag "${cmd}")
  string(SUBSTRING "${tag}" 0 20 tag)
  add_test(NAME cli.write_full_${tag} COMMAND sh -c "'${QF}' ${cmd} > /dev/full; echo rc=$?")
  set_tests_properties(cli.write_full_${tag} PROPERTIES
    PASS_REGULAR_EXPRESSION "^(quatframe: cannot write standard output: No space left on device\nrc=1|rc=1\nquatframe: cannot write standard output: No space left on device)\n$")
endforeach()
add_test(NAME cli.write_full_mean COMMAND sh -c "'${QF}' mean < '${DATA}/mean.txt' > /dev/full; echo rc=$?")
set_tests_properties(cli.write_full_mean PROPERTIES PASS_REGULAR_EXPRESSION "No space left on device\n(.|\n)*rc=1")
add_test(NAME cli.write_full_align COMMAND sh -c "'${QF}' align < '${DATA}/align.txt' > /dev/full; echo rc=$?")
set_tests_properties(cli.write_full_align PROPERTIES PASS_REGULAR_EXPRESSION "No space left on device\n(.|\n)*rc=1")
add_test(NAME cli.write_file_size_limit COMMAND sh -c
  "ulimit -f 4; i=0; while [ $i -lt 1500 ]; do echo '1 0 0 0'; i=$((i+1)); done | '${QF}' convert --from quat --to rotvec > '${CMAKE_CURRENT_BINARY_DIR}/limit.out'; echo rc=$?")
set_tests_properties(cli.write_file_size_limit PROPERTIES PASS_REGULAR_EXPRESSION "File too large\n(.|\n)*rc=1")
# --json is JSON Lines: every output line parses (comment and blank lines are dropped).
add_test(NAME cli.json_lines_parse COMMAND sh -c
  "'${QF}' convert --from quat --to rotvec --json < '${DATA}/comments.txt' | /usr/bin/python3 -c 'import json,sys; rows=[json.loads(l) for l in sys.stdin]; print(len(rows), rows[1][\"rotvec\"])'")
set_tests_properties(cli.json_lines_parse PROPERTIES PASS_REGULAR_EXPRESSION "^2 \\[0.0, 0.0, -3.141592653589793\\]\n$")
# "--" before the numbers keeps their order (the seed: ^B v = (v_y, −v_x, v_z)).
cli_test(frames_dashes_keep_order RC 0 OUT "^2 1 3\n$" ARGS frames ${SEED} --from A --to B --vector -- -1 2 3)
cli_test(frames_point_dashes RC 0 OUT "^2 1 3\n$" ARGS frames ${SEED} --from A --to B --point -- -1 2 3)
# The gimbal lock of a rotation computed elsewhere: scipy's quaternion for ZYX (0.3, π/2, 0.7),
# made a frame rotation (conjugate, scalar first). The angles still rebuild it (yaw − roll = −0.4).
cli_test(gimbal_scipy_quaternion RC 0
  OUT "^0.2636476090008061[0-9]* 1.570796326794896[0-9]* 0.663647609000806[0-9]*  # gimbal lock: the middle angle is [0-9.e-]+ rad from it"
  ARGS convert --from quat --to euler --seq zyx --intrinsic -- 0.6930117232058353 -0.14048043101898117 -0.6930117232058352 0.1404804310189811)
cli_test(gimbal_scipy_quaternion_json RC 0 OUT "\"gimbal_lock\":true,\"intrinsic\":true,\"lock_distance\":[0-9.e-]+,"
  ARGS convert --from quat --to euler --seq zyx --intrinsic --json -- 0.6930117232058353 -0.14048043101898117 -0.6930117232058352 0.1404804310189811)
# Printed to 4 decimals (as tf tools print), 1.1e-5 off unit norm (--normalize): ZYX (0.3, π/2, 0.7)
# stays on the lock (its components pair up exactly); ZYX (0.3, π/2 − 1e-3, 0.7) is 1e-3 rad from it:
# not a lock at scipy's 1e-7, flagged with a looser --gimbal-tolerance, the distance in --json.
cli_test(gimbal_four_decimals_on_lock RC 0 OUT "\"gimbal_lock\":true,"
  ARGS convert --normalize --convention ros --from quat --to euler --seq ZYX --json -- 0.1405 0.6930 -0.1405 0.6930)
cli_test(gimbal_four_decimals_default RC 0 OUT "\"gimbal_lock\":false,\"intrinsic\":true,\"lock_distance\":0.0009[0-9]+,"
  ARGS convert --normalize --convention ros --from quat --to euler --seq ZYX --json -- 0.1406 0.6927 -0.1403 0.6933)
cli_test(gimbal_four_decimals_tolerance RC 0 OUT "\"gimbal_lock\":true,"
  ARGS convert --normalize --gimbal-tolerance 1e-2 --convention ros --from quat --to euler --seq ZYX --json -- 0.1406 0.6927 -0.1403 0.6933)
cli_test(gimbal_text_comment RC 0 OUT "  # gimbal lock: the middle angle is 0.0009[0-9]+ rad from it; first and third are determined only together\n$"
  ARGS convert --normalize --gimbal-tolerance 1e-2 --convention ros --from quat --to euler --seq ZYX -- 0.1406 0.6927 -0.1403 0.6933)

# ---- Exit codes: 0 success, 1 bad data, 2 bad usage ----
cli_test(exit_bad_data RC 1 ERR "^quatframe: value 3 'abc' is not a number\n$" ARGS convert --from quat --to quat 1 0 abc 0)
cli_test(exit_bad_usage RC 2 ERR "^quatframe: unknown format 'quaternion' for --from" ARGS convert --from quaternion --to quat 1 0 0 0)
cli_test(exit_missing_option RC 2 ERR "^quatframe: --to is required" ARGS convert --from quat 1 0 0 0)

# ---- Issue 26: nothing crashes, nothing comes back silently wrong (each failed before) ----
# A result that overflows is an error naming the line and the largest value, never inf or null.
set(OVERFLOWS "a result overflows: its magnitude is beyond 1.8e308, the largest double; the values are finite but too large to compute with: the largest is value 1 \\(1e\\+308\\)")
cli_test(overflow_compose RC 1 OUT "^$" ERR "^quatframe: ${OVERFLOWS}\n$"
  ARGS compose --format xyz-quat -- 1e308 0 0 1 0 0 0 1e308 0 0 1 0 0 0)
cli_test(overflow_compose_json RC 1 OUT "^$" ERR "^quatframe: ${OVERFLOWS}\n$"
  ARGS compose --format xyz-quat --json -- 1e308 0 0 1 0 0 0 1e308 0 0 1 0 0 0)
cli_test(overflow_stream RC 1 STDIN overflow.txt OUT "^0 0 0 1 0 0 0\n$" ERR "^quatframe: line 2: ${OVERFLOWS}\n$"
  ARGS compose --format xyz-quat)
cli_test(overflow_keep_going_json RC 1 STDIN overflow.txt
  OUT "^\\{\"quat\":\\[1.0,0.0,0.0,0.0\\],\"translation\":\\[0.0,0.0,0.0\\]\\}\n\\{\"error\":\"line 2: a result overflows: [^\n]*\"\\}\n$"
  ARGS compose --format xyz-quat --json --keep-going)
cli_test(overflow_apply_points RC 1 OUT "^$" ERR "^quatframe: a result overflows: .* the largest is value 1 \\(1e\\+308\\)\n$"
  ARGS apply --format xyz-quat --by 1e308,0,0,1,0,0,0 --carry b-to-a --points -- 1e308 0 0)
cli_test(overflow_rates RC 1 STDIN rates_overflow.txt OUT "^$" ERR "^quatframe: a result overflows: " ARGS rates)
cli_test(overflow_frames_json RC 1 OUT "^$" ERR "^quatframe: a result overflows: " ARGS frames ${DATA}/huge_origins.toml --from A --to B --json)
cli_test(overflow_draw_frames RC 1 OUT "^$" ERR "^quatframe: a coordinate of the picture is not finite: the input's values are too large to draw\n$"
  ARGS draw frames ${DATA}/huge_origins.toml)
# The library's non_finite from finite input (a rotation vector longer than the largest double) says so.
cli_test(finite_too_large RC 1 ERR "^quatframe: [^\n]*; the values are finite but too large to compute with: the largest is value 1 \\(1.5e\\+308\\)\n$"
  ARGS convert --fast --from rotvec --to quat 1.5e308 1.5e308 0)
# NaN, infinite and negative tolerances are usage errors, on every subcommand that takes one.
cli_test(tolerance_nan RC 2 ERR "^quatframe: --tolerance: takes a finite number > 0, got 'nan'\n$" ARGS convert --from quat --to quat --tolerance nan 2 0 0 0)
cli_test(tolerance_negative RC 2 ERR "^quatframe: --tolerance: takes a finite number > 0, got '-1'\n$" ARGS convert --from quat --to quat --tolerance -1 2 0 0 0)
cli_test(tolerance_nan_mean RC 2 STDIN mean.txt ERR "^quatframe: --tolerance: takes a finite number > 0, got 'nan'\n$" ARGS mean --tolerance nan)
cli_test(tolerance_nan_draw RC 2 OUT "^$" ERR "^quatframe: --tolerance: takes a finite number > 0, got 'nan'\n$" ARGS draw slerp --tolerance nan -- 1 0 0 0 2 0 0 0)
cli_test(gimbal_tolerance_nan RC 2 ERR "^quatframe: --gimbal-tolerance: takes a finite number >= 0, got 'nan'\n$"
  ARGS convert --from quat --to euler --seq zyx --intrinsic --gimbal-tolerance nan 0.5 -0.5 -0.5 0.5)
# A line over --max-line-bytes (default 1 MiB) is an error naming it, read in bounded memory.
set(TOO_LONG "is longer than 1048576 bytes \\(--max-line-bytes\\): not a line of numbers")
add_test(NAME cli.line_too_long COMMAND sh -c
  "head -c 2097152 /dev/zero | tr '\\000' ' ' | '${QF}' convert --from quat --to quat 2>&1; echo rc=$?")
set_tests_properties(cli.line_too_long PROPERTIES PASS_REGULAR_EXPRESSION "^quatframe: line 1 ${TOO_LONG}\nrc=1\n$")
add_test(NAME cli.line_too_long_third COMMAND sh -c
  "{ printf '1 0 0 0\\n0 1 0 0\\n'; head -c 2097152 /dev/zero | tr '\\000' 1; } | '${QF}' convert --from quat --to quat --keep-going 2>&1; echo rc=$?")
set_tests_properties(cli.line_too_long_third PROPERTIES PASS_REGULAR_EXPRESSION "^1 0 0 0\n0 1 0 0\nquatframe: line 3 ${TOO_LONG}\nrc=1\n$")
# The memory bound (ulimit -v) holds the plain build to it; a sanitizer build reserves terabytes of
# shadow address space at start, so there the bound is left off and only the error is checked.
if(QUATFRAME_SANITIZE)
  set(MEMORY_BOUND_1G "")
  set(MEMORY_BOUND_2G "")
else()
  set(MEMORY_BOUND_1G "ulimit -v 1000000; ")
  set(MEMORY_BOUND_2G "ulimit -v 2000000; ")
endif()
add_test(NAME cli.dev_zero COMMAND sh -c "${MEMORY_BOUND_1G}timeout 20 '${QF}' convert --from quat --to quat < /dev/zero 2>&1; echo rc=$?")
set_tests_properties(cli.dev_zero PROPERTIES PASS_REGULAR_EXPRESSION "^quatframe: line 1 ${TOO_LONG}\nrc=1\n$" TIMEOUT 30)
add_test(NAME cli.nul_stream COMMAND sh -c "head -c 5000000 /dev/zero | '${QF}' mean 2>&1; echo rc=$?")
set_tests_properties(cli.nul_stream PROPERTIES PASS_REGULAR_EXPRESSION "^quatframe: line 1 ${TOO_LONG}\nrc=1\n$")
add_test(NAME cli.max_line_bytes_option COMMAND sh -c
  "printf '1 0 0 0\\n1 0 0 0 # a comment\\n' | '${QF}' convert --from quat --to quat --max-line-bytes 7 2>&1; echo rc=$?")
set_tests_properties(cli.max_line_bytes_option PROPERTIES PASS_REGULAR_EXPRESSION
  "^1 0 0 0\nquatframe: line 2 is longer than 7 bytes \\(--max-line-bytes\\): not a line of numbers\nrc=1\n$")
cli_test(max_line_bytes_zero RC 2 ERR "^quatframe: --max-line-bytes: " ARGS convert --from quat --to quat --max-line-bytes 0)
# --columns: checked before anything is allocated, as usage errors.
add_test(NAME cli.columns_huge_range COMMAND sh -c
  "${MEMORY_BOUND_2G}'${QF}' convert --from quat --to quat --columns 1-4000000000 < /dev/null 2>&1; echo rc=$?")
set_tests_properties(cli.columns_huge_range PROPERTIES PASS_REGULAR_EXPRESSION
  "^quatframe: --columns '1-4000000000': field 4000000000 is beyond any line of at most 1048576 bytes \\(--max-line-bytes\\) \\(give 1-based fields as in cut -f: 2,3,4,5 or 2-5\\)\nrc=2\n$")
cli_test(columns_too_many RC 2 ERR "^quatframe: --columns '1-65': 65 fields picked, at most 64 may be" ARGS convert --from quat --to quat --columns 1-65)
cli_test(columns_reversed RC 2 ERR "^quatframe: --columns '5-2': the range '5-2' goes down; write 2-5 " ARGS convert --from quat --to quat --columns 5-2)
cli_test(columns_negative RC 2 ERR "^quatframe: --columns '-3': '-3': fields count from 1, and a range needs both ends" ARGS convert --from quat --to quat --columns=-3)
cli_test(columns_zero RC 2 ERR "^quatframe: --columns '0-3': fields count from 1 " ARGS convert --from quat --to quat --columns 0-3)
# Control characters, NUL and invalid UTF-8 from the input or the command line are escaped in
# every message (cat -v would show a raw one as ^[ or ^@).
function(cli_stderr_test name stdin args regex)
  set(err ${CMAKE_CURRENT_BINARY_DIR}/${name}.err)
  add_test(NAME cli.${name} COMMAND sh -c "printf '${stdin}' | '${QF}' ${args} 2>'${err}'; echo rc=$?; cat -v '${err}'")
  set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
cli_stderr_test(escape_in_message "1 0 \\033[31mred 0\\n" "convert --from quat --to quat"
  "^rc=1\nquatframe: line 1: value 3 '\\\\x1b\\[31mred' is not a number\n$")
cli_stderr_test(nul_in_message "1 0 a\\000b 0\\n" "convert --from quat --to quat"
  "^rc=1\nquatframe: line 1: value 3 'a\\\\0b' is not a number\n$")
cli_stderr_test(escape_in_argument "" "convert --from \"$(printf 'q\\033]0;x\\007')\" --to quat 1 0 0 0"
  "^rc=2\nquatframe: unknown format 'q\\\\x1b]0;x\\\\x07' for --from: use ")
cli_stderr_test(escape_cli11_message "" "convert --from quat --to quat \"--bogus$(printf '\\033')\""
  "^rc=2\nquatframe: [^\n]*--bogus\\\\x1b")
add_test(NAME cli.invalid_utf8_keep_going_json COMMAND sh -c
  "printf '1 0 \\377 0\\n' | '${QF}' convert --from quat --to quat --keep-going --json 2>/dev/null; echo rc=$?")
set_tests_properties(cli.invalid_utf8_keep_going_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^\\{\"error\":\"line 1: value 3 '\\\\\\\\xff' is not a number\"\\}\nrc=1\n$")
# A field that is not UTF-8 cannot go into JSON: named, instead of nlohmann's type_error.316.
add_test(NAME cli.columns_json_not_utf8 COMMAND sh -c
  "printf 's,qw,qx,qy,qz\\n\\377,1,0,0,0\\n' | '${QF}' convert --from quat --to quat --columns 2-5 --header --json 2>&1; echo rc=$?")
set_tests_properties(cli.columns_json_not_utf8 PROPERTIES PASS_REGULAR_EXPRESSION
  "^quatframe: line 2: field 1 '\\\\xff' is not UTF-8: JSON cannot carry it\nrc=1\n$")
# The not-unit hint names only options the subcommand has: frames and draw tree have neither.
cli_test(frames_no_hint RC 1 ERR "bad_quat.toml:4: frames.B.quat: quaternion norm is [0-9.]+, not 1 \\(tolerance [^)]*\\)\n$" ARGS frames ${DATA}/bad_quat.toml)
cli_test(draw_tree_no_hint RC 1 ERR "bad_quat.toml:4: frames.B.quat: quaternion norm is [0-9.]+, not 1 \\(tolerance [^)]*\\)\n$" ARGS draw tree ${DATA}/bad_quat.toml)
cli_test(draw_slerp_hint RC 1 ERR "; --tolerance sets how far from 1 a norm may be, --normalize accepts any non-zero value\n$" ARGS draw slerp -- 1 0 0 0 2 0 0 0)
cli_test(unknown_command RC 2 ERR "^quatframe: unknown command 'cnvert': use one of example, convert," ARGS cnvert --from quat)

# ---- Input hygiene ----
cli_test(bom_accepted RC 0 STDIN bom.txt OUT "^0 0 0\n$" ARGS convert --from quat --to rotvec)
cli_test(empty_field RC 1 ERR "^quatframe: value 2 is empty \\(a comma with no number before it\\)\n$" ARGS convert --from quat --to quat -- 1,,0,0,0)
cli_test(trailing_comma RC 1 ERR "^quatframe: value 5 is empty \\(a comma with no number after it\\)\n$" ARGS convert --from quat --to quat -- 1,0,0,0,)
cli_test(long_token_cut RC 1 ERR "^quatframe: value 1 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx…' \\([0-9]+ bytes\\) is not a number\n$"
  ARGS convert --from rotvec --to quat xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx 0 0)
cli_test(count_names_order RC 1 ERR "^quatframe: expected 4 values for quat \\(x y z w\\), got 3\n$" ARGS convert --from quat --convention ros --to rotvec 0 0 1)
cli_test(norm_hint RC 1 ERR "not 1 \\(tolerance 1e-06\\); --tolerance sets how far from 1 a norm may be, --normalize accepts any non-zero value\n$"
  ARGS convert --from quat --to quat 2 0 0 0)
cli_test(normalize RC 0 OUT "^0.7071067811865476 0 0 -0.7071067811865476\n$" ARGS convert --normalize --from quat --to quat 2 0 0 -2)
cli_test(normalize_zero RC 1 ERR "^quatframe: quaternion is zero" ARGS convert --normalize --from quat --to quat 0 0 0 0)
cli_test(seq_upper_is_intrinsic RC 0 OUT "^0.5 -0.5 -0.5 0.5\n$" ARGS convert --from euler --seq ZYX --degrees --to quat -- -90 90 0)
cli_test(seq_upper_with_extrinsic RC 2 ERR "^quatframe: --seq ZYX is intrinsic \\(scipy's upper case\\) but --extrinsic was given"
  ARGS convert --from euler --seq ZYX --extrinsic --to quat -- 0 0 0)
cli_test(seq_mixed_case RC 2 ERR "mixed case" ARGS convert --from euler --seq Zyx --intrinsic --to quat -- 0 0 0)

# ---- Conventions by name (both the quaternion and the matrix) ----
# B = A turned 90° about z: frame ^A_B q = (√2/2, 0, 0, −√2/2); ROS/scipy: x y z w = (0, 0, √2/2, √2/2).
cli_test(convention_ros_in RC 0 OUT "^0.7071067811865476 0 0 -0.7071067811865476\n$"
  ARGS convert --from quat --from-convention ros --to quat -- 0 0 0.7071067811865476 0.7071067811865476)
cli_test(convention_ros_out RC 0 OUT "^0 0 0.7071067811865476 0.7071067811865476\n$"
  ARGS convert --from axis-angle --degrees --to quat --convention ros -- 0 0 1 90)
cli_test(convention_eigen_out RC 0 OUT "^0.7071067811865476 0 0 0.7071067811865476\n$"
  ARGS convert --from axis-angle --degrees --to quat --convention eigen -- 0 0 1 90)
cli_test(convention_jpl_out RC 0 OUT "^0 0 0.7071067811865476 0.7071067811865476\n$"
  ARGS convert --from axis-angle --degrees --to quat --convention jpl -- 0 0 1 90)
# The matrix too: scipy's as_matrix() of a 90° turn about z is [[0,-1,0],[1,0,0],[0,0,1]], the transpose of ^A_B M.
cli_test(convention_scipy_matrix RC 0 OUT "^${ZERO} -1 0 1 ${ZERO} 0 0 0 1\n$"
  ARGS convert --from axis-angle --degrees --to matrix --convention scipy -- 0 0 1 90)
cli_test(convention_frame_matrix RC 0 OUT "^${ZERO} 1 0 -1 ${ZERO} 0 0 0 1\n$"
  ARGS convert --from axis-angle --degrees --to matrix -- 0 0 1 90)
cli_test(convention_json RC 0 OUT "^\\{\"active\":true,\"convention\":\"ros\",\"order\":\"xyzw\",\"quat\":"
  ARGS convert --from axis-angle --degrees --to quat --convention ros --json -- 0 0 1 90)
cli_test(convention_unknown RC 2 ERR "^quatframe: unknown convention 'ros2' for --convention" ARGS convert --from quat --to quat --convention ros2 1 0 0 0)
# ROS roll, pitch, yaw (tf2's setRPY / getRPY: extrinsic x y z).
cli_test(seq_rpy RC 0 OUT "^10 20 30\n$" ARGS convert --from euler --from-seq ZYX --degrees --to euler --to-seq rpy -- 30 20 10)
# Between two Euler sequences: intrinsic ZYX (30, 20, 10) is extrinsic xyz (10, 20, 30); --intrinsic or
# --extrinsic applies to both sides, scipy's upper case to one.
cli_test(euler_to_euler RC 0 OUT "^10 20 30\n$" ARGS convert --from euler --from-seq ZYX --to euler --to-seq xyz --extrinsic --degrees -- 30 20 10)
cli_test(euler_to_euler_same_frame RC 0 OUT "^-1.116054677004637[0-9]* 22.24218091030951[0-9]* 28.45177525658549[0-9]*\n$"
  ARGS convert --from euler --from-seq zyx --intrinsic --to euler --to-seq xyz --degrees -- 30 20 10)

# ---- Tabular data ----
# A ROS IMU log: stamp,qx,qy,qz,qw → stamp,roll,pitch,yaw in degrees (values: scipy's
# Rotation.from_quat(q).as_euler('xyz', degrees=True), see tests/cli/scipy_check.py).
cli_test(columns_imu_csv RC 0 STDIN ../../../examples/data/imu.csv
  OUT "^stamp,roll,pitch,yaw,gimbal_lock\n1.5,0,0,0,false\n2.0,0,0,90,false\n2.5,0,90,0,true\n$"
  ARGS convert --from quat --convention ros --columns 2-5 --header --to euler --seq rpy --degrees)
cli_test(columns_json RC 0 STDIN ../../../examples/data/imu.csv OUT "^\\{\"euler\":\\{\"angles\":\\[0.0,0.0,0.0\\],.*\"fields\":\\{\"stamp\":\"1.5\"\\}\\}\n"
  ARGS convert --from quat --convention ros --columns 2-5 --header --to euler --seq rpy --degrees --json)
cli_test(columns_tsv RC 0 STDIN ../../../examples/data/imu.csv OUT "^stamp\troll\tpitch\tyaw\tgimbal_lock\n1.5\t0\t0\t0\tfalse\n"
  ARGS convert --from quat --convention ros --columns 2-5 --header --delimiter tab --to euler --seq rpy --degrees)
cli_test(columns_missing RC 1 ERR "^quatframe: line 1 \\(the header\\): --columns names field 6, the header has 5\n$" STDIN ../../../examples/data/imu.csv
  ARGS convert --from quat --convention ros --columns 4-7 --header --to euler --seq rpy)
cli_test(columns_bad_list RC 2 ERR "^quatframe: --columns '2-x'" ARGS convert --from quat --to quat --columns 2-x)
cli_test(delimiter_csv_out RC 0 OUT "^0,0,0.7071067811865476,0.7071067811865476\n$"
  ARGS convert --from axis-angle --degrees --to quat --convention ros --delimiter comma -- 0 0 1 90)

# ---- Operations on streams ----
# The seed: ^A_C q = ^B_C q ⊗ ^A_B q; chained A → B (z 90°) then B → C gives C, A's y 90°.
cli_test(compose_seed RC 0 OUT "^0.7071067811865476 0 -0.7071067811865476 0\n$"
  ARGS compose -- 0.7071067811865476 0 0 -0.7071067811865476 0.5 -0.5 -0.5 0.5)
cli_test(compose_fixed_first RC 0 OUT "^0.7071067811865476 0 -0.7071067811865476 0\n$"
  ARGS compose --first 0.7071067811865476,0,0,-0.7071067811865476 -- 0.5 -0.5 -0.5 0.5)
cli_test(compose_first_and_then RC 2 ERR "^quatframe: give --first or --then, not both\n$"
  ARGS compose --first 1,0,0,0 --then 1,0,0,0)
cli_test(compose_fixed_then RC 0 OUT "^0.7071067811865476 0 -0.7071067811865476 0\n$"
  ARGS compose --then 0.5,-0.5,-0.5,0.5 -- 0.7071067811865476 0 0 -0.7071067811865476)
cli_test(inverse_seed RC 0 OUT "^0.7071067811865476 0 0 0.7071067811865476\n$" ARGS inverse -- 0.7071067811865476 0 0 -0.7071067811865476)
# A's origin in B is (0, −1, 0), to the long double's rounding (1e-19 where the answer is 0).
cli_test(inverse_transform RC 0 OUT "^(0|-?[0-9.]+e-(19|2[0-9])) -1 0 0 0 0.7071067811865476 0.7071067811865476\n$"
  ARGS inverse --format xyz-quat --convention ros -- 1 0 0 0 0 -0.7071067811865476 0.7071067811865476)
# The seed's ⑥: ^A_C q and ^B_C q as given (the active quaternions of A and B relative to C).
cli_test(relative_seed RC 0 OUT "^90 -1 0 0 0 0 1\n$"
  ARGS relative --convention eigen --degrees -- 0.7071067811865476 0 -0.7071067811865476 0 0.5 -0.5 -0.5 0.5)
cli_test(apply_seed RC 0 OUT "^0 -1 0\n$" ARGS apply --by 0.7071067811865476,0,0,-0.7071067811865476 --carry a-to-b -- 1 0 0)
cli_test(apply_back RC 0 OUT "^1 0 0\n$" ARGS apply --by 0.7071067811865476,0,0,-0.7071067811865476 --carry b-to-a -- 0 -1 0)
cli_test(apply_points_tf RC 0 OUT "^1 1 0\n$" ARGS apply --format xyz-quat --convention ros --by 1,0,0,0,0,0.7071067811865476,0.7071067811865476 --carry b-to-a --points -- 1 0 0)
cli_test(apply_needs_carry RC 2 ERR "--carry is required" ARGS apply --by 1,0,0,0 -- 1 0 0)
cli_test(slerp_many RC 0 OUT "^1 0 0 0\n0.9238795325112867 0 0 0.3826834323650898\n0.7071067811865476 0 0 0.7071067811865476\n$"
  ARGS slerp --t 0,0.5,1 -- 1 0 0 0 0.7071067811865476 0 0 0.7071067811865476)

# ---- Rigid transforms ----
# B's origin at (1, 2, 3) in A, B = A turned 90° about z. Active 4×4 (ROS, Eigen): [R t; 0 1].
cli_test(transform_to_matrix4 RC 0 OUT "^${ZERO} -1 0 1 1 ${ZERO} 0 2 0 0 1 3 0 0 0 1\n$"
  ARGS convert --from xyz-ypr --degrees --to matrix4 --convention ros -- 1 2 3 90 0 0)
# Frame form: ^A_B T carries A to B, its last column A's origin in B = −M·(1, 2, 3) = (−2, 1, −3).
cli_test(transform_frame_matrix4 RC 0 OUT "^${ZERO} 1 0 -2 -1 ${ZERO} 0 1 0 0 1 -3 0 0 0 1\n$"
  ARGS convert --from xyz-ypr --degrees --to matrix4 -- 1 2 3 90 0 0)
cli_test(matrix4_round_trip RC 0 OUT "^1 2 3 0 0 0.7071067811865476 0.7071067811865476\n$"
  ARGS convert --from matrix4 --to xyz-quat --convention ros -- 0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1)
cli_test(transform_lost RC 1 ERR "^quatframe: the input's translation \\(1 2 3\\) would be lost in quat"
  ARGS convert --from xyz-ypr --to quat -- 1 2 3 0 0 0)
cli_test(matrix4_bad_row RC 1 ERR "^quatframe: matrix4's last row is 0 0 1 1, not 0 0 0 1\n$"
  ARGS convert --from matrix4 --to xyz-quat -- 1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1)
# A camera extrinsic pasted from tf2_echo into a frames file with convention = "ros": the camera's
# optical axis (z) points along base_link's x; its origin is (0.1, 0, 0.5).
cli_test(frames_ros_file_point RC 0 OUT "^1.1 0 0.5\n$" ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/tf_camera.toml --from camera --to base_link --point 0 0 1)
cli_test(frames_ros_echo RC 0
  OUT "^camera relative to base_link \\(ros convention, as tf2_echo base_link camera prints it\\).*\n- Translation: \\[0.1, 0, 0.5\\]\n- Rotation: in Quaternion \\(xyzw\\) \\[-0.5, 0.5, -0.5, 0.5\\]\n- Rotation: in RPY \\(radian\\) \\[-1.570796326794896[0-9]*, 0, -1.570796326794896[0-9]*\\]\n"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/tf_camera.toml --from camera --to base_link --convention ros)
# --time latest: the latest time every moving frame on the path has data (tf2's Time(0)); the
# robot's base has samples at 0 and 10 s, so the camera in the world is at 10 s.
cli_test(frames_time_latest RC 0
  OUT "^camera relative to world \\(ros convention, as tf2_echo world camera prints it\\).*\nAt time 10 \\(the latest common time\\)\n- Translation: \\[2, 0.2, 0.5\\]\n"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --from camera --to world --time latest --convention ros)
cli_test(frames_time_latest_json RC 0 OUT "\"latest\":true.*\"time\":10.0"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --from camera --to world --time latest --json)
# A static path has no time: the transform, and no "At time".
cli_test(frames_time_latest_static RC 0 OUT "^base from camera: carries camera coordinates to base"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --from camera --to base --time latest)
cli_test(frames_time_latest_needs_a_path RC 2
  ERR "^quatframe: --time latest needs --from/--to or --relative: it is the latest time of their path\n$"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --time latest)
cli_test(frames_time_not_a_number RC 2 ERR "^quatframe: --time takes a number of seconds or 'latest', got 'soon'\n$"
  ARGS frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --from camera --to world --time soon)

# The tool against scipy (python3-scipy) on the cookbook's tasks, and the cookbook itself: every
# command in docs/cookbook.md run and its output compared.
add_test(NAME cli.scipy_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_check.py ${QF} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.cookbook COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cookbook.py ${QF} ${PROJECT_SOURCE_DIR})
cli_test(help_exit_codes RC 0 OUT "Exit status: 0 success, 1 bad data \\(or a failed write\\), 2 bad usage" ARGS --help)
add_test(NAME cli.help_write_full COMMAND sh -c "'${QF}' --help > /dev/full; echo rc=$?")
set_tests_properties(cli.help_write_full PROPERTIES PASS_REGULAR_EXPRESSION "cannot write standard output\n(.|\n)*rc=1")
# --keep-going with --columns: the bad line's marker in its place, the others converted.
add_test(NAME cli.columns_keep_going COMMAND sh -c
  "printf 's,qx,qy,qz,qw\\n1,0,0,0,1\\n2,0,x,0,1\\n3,,0,0,1\\n' | '${QF}' convert --from quat --convention ros --columns 2-5 --header --to rotvec --keep-going 2>/dev/null; echo rc=$?")
set_tests_properties(cli.columns_keep_going PROPERTIES PASS_REGULAR_EXPRESSION
  "^s,rotvec_x,rotvec_y,rotvec_z\n1,0,0,0\n# error: line 3: field 3 'x' is not a number\n# error: line 4: field 2 is empty\nrc=1\n$")

# draw: the README's picture is the tool's current output (scripts/pictures regenerates it);
# pictures of the tree and frames of the example files; bad input and a failed write named.
cli_test(draw_example_is_current RC 0 EXACT ../../../docs/pictures/example.svg ARGS draw example)
cli_test(draw_tree_seed RC 0 OUT "<text[^>]*>zyx intrinsic: [(]" ARGS draw tree ${PROJECT_SOURCE_DIR}/examples/frames/seed.toml)
cli_test(draw_tree_quat RC 0 OUT "\\^[A-Za-z_]+_[A-Za-z_]+ q [(]w x y z[)] = " ARGS draw tree --rotation quat ${PROJECT_SOURCE_DIR}/examples/frames/seed.toml)
cli_test(draw_frames_moving_default_time RC 0 OUT "at t = 10 s" ARGS draw frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml)
cli_test(draw_frames_time_outside RC 1 ERR "^quatframe: .*" ARGS draw frames --time 99 ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml)
cli_test(draw_frames_missing_file RC 1 ERR "^quatframe: .*no-such.toml" ARGS draw frames ${DATA}/no-such.toml)
cli_test(draw_euler_two_angles RC 1 ERR "^quatframe: draw euler takes three angles, got 2\n$" ARGS draw euler --seq zyx --intrinsic -- 1 2)
cli_test(draw_euler_no_frame RC 2 ERR "needs exactly one of --intrinsic or --extrinsic" ARGS draw euler --seq zyx -- 1 2 3)
cli_test(draw_euler_lock RC 0 OUT "GIMBAL LOCK" ARGS draw euler --seq ZYX --degrees -- 10 90 20)
cli_test(draw_slerp_not_unit RC 1 ERR "^quatframe: .*norm" ARGS draw slerp -- 1 0 0 0 2 0 0 0)
cli_test(draw_bad_view RC 2 ERR "^quatframe: --view 'a,b': " ARGS draw example --view a,b)
cli_test(draw_unwritable RC 1 ERR "^quatframe: cannot write /nonexistent-dir/x.svg: No such file or directory\n$" ARGS draw example -o /nonexistent-dir/x.svg)
cli_test(draw_png RC 0 ARGS draw example -o ${CMAKE_CURRENT_BINARY_DIR}/example.png)
cli_test(draw_tree_is_current RC 0 EXACT ../../../docs/pictures/robot_tree.svg ARGS draw tree ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml)
cli_test(draw_frames_is_current RC 0 EXACT ../../../docs/pictures/robot_frames.svg ARGS draw frames ${PROJECT_SOURCE_DIR}/examples/frames/robot.toml --time 10 --axis-length 0.4)
cli_test(draw_euler_is_current RC 0 EXACT ../../../docs/pictures/euler_lock.svg ARGS draw euler --seq zyx --intrinsic --degrees -- 30 90 20)
include(${CMAKE_CURRENT_LIST_DIR}/frames_limits.cmake)
