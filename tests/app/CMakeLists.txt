# Command-line behaviour: help, version, usage errors, and the demo's output.
set(viscon_exe $<TARGET_FILE:viscon_app>)
add_test(NAME app_help COMMAND ${viscon_exe} --help)
set_tests_properties(app_help PROPERTIES PASS_REGULAR_EXPRESSION "demo")
add_test(NAME app_version COMMAND ${viscon_exe} --version)
set_tests_properties(app_version PROPERTIES PASS_REGULAR_EXPRESSION "^viscon ${PROJECT_VERSION}")
add_test(NAME app_unknown_option COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DARGS=--no-such-option -DEXPECT_RC=2
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_unknown_subcommand COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DARGS=frobnicate -DEXPECT_RC=2
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# `viscon demo`: the report and its agreement with the files it wrote; then the report in
# headless Chromium (skipped where Chromium is absent).
add_test(NAME app_demo COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_demo.cmake)
set_tests_properties(app_demo PROPERTIES FIXTURES_SETUP demo_report TIMEOUT 900)
add_test(NAME app_report_browser COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_browser.cmake)
set_tests_properties(app_report_browser PROPERTIES FIXTURES_REQUIRED demo_report TIMEOUT 400
                     SKIP_REGULAR_EXPRESSION "SKIPPED: Chromium not found")
add_test(NAME app_validate_ok COMMAND ${viscon_exe} validate ${PROJECT_SOURCE_DIR}/tests/io/data/peg_in_hole.yaml)
set_tests_properties(app_validate_ok PROPERTIES PASS_REGULAR_EXPRESSION "scene 'peg_in_hole' is valid")
add_test(NAME app_validate_missing COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DARGS=validate\;/nonexistent.yaml -DEXPECT_RC=2
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_validate_bad COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DARGS=validate\;${PROJECT_SOURCE_DIR}/tests/io/data/bad_cone.yaml -DEXPECT_RC=2
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# `viscon render`: both files from the example scene, the default output, and bad input.
add_test(NAME app_render COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/io/data/peg_in_hole.yaml
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render.cmake)
add_test(NAME app_render_malformed COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=render;${CMAKE_CURRENT_SOURCE_DIR}/data/malformed_scene.yaml"
         -DEXPECT_RC=2 -DEXPECT_MESSAGE=malformed_scene.yaml
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_render_missing_scene COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=render;${CMAKE_CURRENT_BINARY_DIR}/no_such_scene.yaml" -DEXPECT_RC=2
         -DEXPECT_MESSAGE=no_such_scene.yaml
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# `viscon render --plan`: a plan's steps over its scene; a plan for another scene is bad input.
add_test(NAME app_render_plan COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/sim/data/fig3.yaml
         -DPLAN=${PROJECT_SOURCE_DIR}/tests/sim/data/fig3_vision.json
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render_plan
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_plan.cmake)
add_test(NAME app_render_plan_other_scene COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=render;${PROJECT_SOURCE_DIR}/tests/sim/data/wide_hole.yaml;--plan;${PROJECT_SOURCE_DIR}/tests/sim/data/fig3_vision.json;--svg;${CMAKE_CURRENT_BINARY_DIR}/other.svg"
         -DEXPECT_RC=2 "-DEXPECT_MESSAGE=is for scene 'fig3'"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# `viscon plan`: the Fig. 3 plan, no plan (exit 3), invalid start/goal and bad options (2).
add_test(NAME app_plan_fig3 COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DSCENE=${PROJECT_SOURCE_DIR}/examples/fig3.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/plan
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plan.cmake)
add_test(NAME app_plan_infeasible COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/tests/planning/data/covered_hole.yaml;-q"
         -DEXPECT_RC=3 -DEXPECT_MESSAGE=infeasible
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# A beam that cuts the search proves nothing: 'pruned', exit 3.
add_test(NAME app_plan_pruned COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/tests/planning/data/covered_hole.yaml;-q;--beam;4"
         -DEXPECT_RC=3 -DEXPECT_MESSAGE=pruned
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# Out-of-range search options name their flag: exit 2.
add_test(NAME app_plan_bad_directions COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/examples/fig3.yaml;-q;--directions;100000000"
         -DEXPECT_RC=2 -DEXPECT_MESSAGE=--directions
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_plan_invalid_start COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/tests/planning/data/start_in_obstacle.yaml;-q"
         -DEXPECT_RC=2 -DEXPECT_MESSAGE=start
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_plan_invalid_goal COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/tests/planning/data/goal_in_free_space.yaml;-q"
         -DEXPECT_RC=2 -DEXPECT_MESSAGE=goal
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_plan_bad_sensing COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${PROJECT_SOURCE_DIR}/examples/fig3.yaml;--sensing;force,sonar"
         -DEXPECT_RC=2 -DEXPECT_MESSAGE=sonar
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_plan_missing_scene COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=plan;${CMAKE_CURRENT_BINARY_DIR}/no_such_scene.yaml" -DEXPECT_RC=2
         -DEXPECT_MESSAGE=no_such_scene.yaml
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# `viscon simulate`: a plan that succeeds, stress failures, and bad input.
set(sim_data ${PROJECT_SOURCE_DIR}/tests/sim/data)
add_test(NAME app_simulate COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DSCENE=${sim_data}/fig3.yaml -DPLAN=${sim_data}/fig3_vision.json
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/simulate
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_simulate.cmake)
function(viscon_simulate_error name message)
  add_test(NAME app_simulate_${name} COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
           "-DARGS=simulate;${ARGN}" -DEXPECT_RC=2 "-DEXPECT_MESSAGE=${message}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
set(fig3_args ${sim_data}/fig3.yaml --plan ${sim_data}/fig3_vision.json --seed 1)
viscon_simulate_error(other_scene "not for scene 'wide_hole'"
                      ${sim_data}/wide_hole.yaml --plan ${sim_data}/fig3_vision.json
                      --trials 10 --seed 1)
viscon_simulate_error(unknown_surface "unknown surface 'Z'"
                      ${sim_data}/fig3.yaml --plan ${CMAKE_CURRENT_SOURCE_DIR}/data/plan_unknown_surface.json
                      --trials 10 --seed 1)
viscon_simulate_error(malformed_plan "malformed_plan.json:7:1: malformed JSON"
                      ${sim_data}/fig3.yaml --plan ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed_plan.json
                      --trials 10 --seed 1)
viscon_simulate_error(missing_plan "no_such_plan.json: cannot read"
                      ${sim_data}/fig3.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/no_such_plan.json
                      --trials 10 --seed 1)
viscon_simulate_error(zero_trials "--trials: expected an integer in [1, 100000000], got '0'"
                      ${fig3_args} --trials 0)
viscon_simulate_error(negative_trials "--trials: expected an integer in [1, 100000000], got '-5'"
                      ${fig3_args} --trials -5)
viscon_simulate_error(unknown_world "unknown world 'moon'" ${fig3_args} --trials 10 --world moon)
viscon_simulate_error(unknown_images "unknown image model 'sonar'" ${fig3_args} --trials 10
                      --world physics --images sonar)
# The physics world runs the fig3 plan (vision, rendered images) with every trial succeeding.
add_test(NAME app_simulate_physics COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=simulate;${sim_data}/fig3.yaml;--plan;${sim_data}/fig3_vision.json;--seed;3;--trials;6;--world;physics;-q"
         -DEXPECT_RC=0 "-DEXPECT_MESSAGE=6 successes (100.00 %)"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
viscon_simulate_error(bad_inflate "--inflate" ${fig3_args} --trials 10 --inflate 0)
# --frames: PUMA frames only, and only of a scene with a camera.
viscon_simulate_error(frames_other_world "--frames: frames are rendered in the PUMA world only"
                      ${fig3_args} --trials 1 --frames ${CMAKE_CURRENT_BINARY_DIR}/simulate_frames)
viscon_simulate_error(frames_no_camera "the scene has no camera to render"
                      ${sim_data}/ledge_friction.yaml --plan ${sim_data}/ledge_friction_release.json
                      --seed 1 --trials 1 --world puma -q --frames ${CMAKE_CURRENT_BINARY_DIR}/simulate_frames)
viscon_simulate_error(no_plan_option "--plan" ${sim_data}/fig3.yaml --trials 10 --seed 1)
# `viscon servo`: an example task with its report, PNG frames, bad input (2), failure (5).
add_test(NAME app_servo COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -DOUT=${CMAKE_CURRENT_BINARY_DIR}/servo
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_servo.cmake)
set_tests_properties(app_servo PROPERTIES TIMEOUT 120)
add_test(NAME app_servo_malformed COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=servo;${CMAKE_CURRENT_SOURCE_DIR}/data/malformed_servo_task.yaml"
         -DEXPECT_RC=2 "-DEXPECT_MESSAGE=servo.camera_rate: expected a number"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_servo_missing_task COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=servo;${CMAKE_CURRENT_BINARY_DIR}/no_such_task.yaml" -DEXPECT_RC=2
         -DEXPECT_MESSAGE=no_such_task.yaml -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_servo_unknown_world COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=servo;${PROJECT_SOURCE_DIR}/examples/servo_type1.yaml;--world;moon" -DEXPECT_RC=2
         "-DEXPECT_MESSAGE=unknown world 'moon'" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME app_servo_degenerate COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=servo;${CMAKE_CURRENT_SOURCE_DIR}/data/servo_degenerate.yaml;--world;kinematic"
         -DEXPECT_RC=5 -DEXPECT_MESSAGE=degenerate -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# Issue 15: every bad input is answered with exit 2 and a message naming the problem.
function(viscon_app_error name rc message)
  add_test(NAME app_${name} COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
           "-DARGS=${ARGN}" -DEXPECT_RC=${rc} "-DEXPECT_MESSAGE=${message}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(fig3_sim ${sim_data}/fig3.yaml --plan ${sim_data}/fig3_vision.json)
# Integer options: a range each, no wrap-around of negatives, nothing that does not fit.
viscon_app_error(demo_negative_trials 2 "--trials: expected an integer in [1, 100000000], got '-5'"
                 demo --trials -5 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
viscon_app_error(demo_negative_physics_trials 2 "--physics-trials: expected an integer in [0, 1000000]"
                 demo --physics-trials -1 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
viscon_app_error(demo_too_many_puma_trials 2 "--puma-trials: expected an integer in [0, 100], got '101'"
                 demo --puma-trials 101 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
viscon_app_error(simulate_camera_rate_model_world 2 "--camera-rate: the model world has no camera frames"
                 simulate ${fig3_sim} --trials 1 --seed 1 --camera-rate 30)
viscon_app_error(simulate_camera_rate_out_of_range 2 "--camera-rate: expected frames per second in [1, 1000], got 0.5"
                 simulate ${fig3_sim} --trials 1 --seed 1 --world puma --camera-rate 0.5)
viscon_app_error(demo_negative_seed 2 "--seed: expected an integer in [0, 18446744073709551615], got '-1'"
                 demo --seed -1 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
viscon_app_error(simulate_huge_trials 2 "got '99999999999999999999' (out of range)"
                 simulate ${fig3_sim} --seed 1 --trials 99999999999999999999)
viscon_app_error(simulate_fraction_trials 2 "--trials: expected an integer in [1, 100000000], got '1.5'"
                 simulate ${fig3_sim} --seed 1 --trials 1.5)
viscon_app_error(simulate_negative_seed 2 "--seed: expected an integer in [0, 18446744073709551615]"
                 simulate ${fig3_sim} --trials 10 --seed -1)
viscon_app_error(simulate_seed_past_64_bits 2 "got '18446744073709551616' (out of range)"
                 simulate ${fig3_sim} --trials 10 --seed 18446744073709551616)
viscon_app_error(simulate_negative_threads 2 "--threads: expected an integer in [0, 1024]"
                 simulate ${fig3_sim} --trials 10 --seed 1 --threads -1)
viscon_app_error(simulate_physics_trials_cap 2 "expected at most 1000000 in the physics world"
                 simulate ${fig3_sim} --seed 1 --trials 2000000 --world physics)
# More threads than cores: the results say how many ran, and a note says so.
viscon_app_error(simulate_threads_capped 0 "the most this machine allows"
                 simulate ${fig3_sim} --trials 50 --seed 1 --threads 1000)
viscon_app_error(plan_negative_beam 2 "--beam: expected an integer in [0, 100000], got '-1'"
                 plan ${PROJECT_SOURCE_DIR}/examples/fig3.yaml --beam -1)
viscon_app_error(plan_huge_directions 2 "--directions: expected an integer in [4, 3600]"
                 plan ${PROJECT_SOURCE_DIR}/examples/fig3.yaml --directions 99999999999999999999)
viscon_app_error(plan_zero_level_nodes 2 "--max-level-nodes: expected an integer in [1, 100000]"
                 plan ${PROJECT_SOURCE_DIR}/examples/fig3.yaml --max-level-nodes 0)
viscon_app_error(servo_zero_frame_every 2 "--frame-every: expected an integer in [1, 1000000]"
                 servo ${PROJECT_SOURCE_DIR}/examples/servo_type1.yaml --frame-every 0)
# Servo tasks: the tick count is bounded; every yaml-cpp surprise names the key and line.
viscon_app_error(servo_huge_duration 2 "servo.duration: 1000000000 s at servo.rate 1000 Hz"
                 servo ${data}/servo_huge_duration.yaml --world kinematic)
viscon_app_error(servo_huge_rate 2 "servo.rate: got 1000000000 Hz; expected at most 100000 Hz"
                 servo ${data}/servo_huge_rate.yaml --world kinematic)
viscon_app_error(servo_complex_key 2 "servo_complex_key.yaml:24:3: (top level): a key that is not a plain name"
                 servo ${data}/servo_complex_key.yaml --world kinematic)
viscon_app_error(servo_duplicate_key 2 "servo_duplicate_key.yaml:24:1: law: duplicate key (first given at line 7)"
                 servo ${data}/servo_duplicate_key.yaml --world kinematic)
viscon_app_error(servo_two_documents 2 "servo_two_documents.yaml:25:1: a second YAML document"
                 servo ${data}/servo_two_documents.yaml --world kinematic)
viscon_app_error(servo_typo_key 2 "servo_typo_key.yaml: featur: unknown key; did you mean 'feature'?"
                 servo ${data}/servo_typo_key.yaml --world kinematic)
viscon_app_error(servo_directory 2 "is a directory; expected a task file" servo ${data})
# Plan files: an overflowing number is malformed JSON; a huge velocity is its direction.
viscon_app_error(simulate_number_overflow 2 "plan_number_overflow.json: malformed JSON: number overflow"
                 simulate ${sim_data}/fig3.yaml --plan ${data}/plan_number_overflow.json --trials 10 --seed 1)
viscon_app_error(simulate_huge_velocity 0 "20 successes (100.00 %)"
                 simulate ${sim_data}/fig3.yaml --plan ${data}/plan_huge_velocity.json --trials 20 --seed 1 -q)
viscon_app_error(simulate_plan_directory 2 "is a directory; expected a plan file"
                 simulate ${sim_data}/fig3.yaml --plan ${data} --trials 10 --seed 1)
# Scenes: duplicate keys, two documents, overflowing coordinates, typos with a suggestion;
# validate runs every check that plan makes before planning, with the same message.
viscon_app_error(validate_duplicate_key 2 "scene_duplicate_key.yaml:26:3: uncertainty.control_cone_deg: duplicate key (first given at line 25)"
                 validate ${data}/scene_duplicate_key.yaml)
viscon_app_error(validate_two_documents 2 "scene_two_documents.yaml:36:1: a second YAML document"
                 validate ${data}/scene_two_documents.yaml)
viscon_app_error(validate_typo_warning_first 2 "camra: unknown key, ignored; did you mean 'camera'?"
                 validate ${data}/scene_typo_camera.yaml)
viscon_app_error(validate_directory 2 "is a directory; expected a scene file" validate ${data})
foreach(cmd validate render plan)
  viscon_app_error(${cmd}_huge_bounds 2 "scene_huge_bounds.yaml:6:12: world.bounds[0]: got -1e308; expected a coordinate of magnitude at most 1e6"
                   ${cmd} ${data}/scene_huge_bounds.yaml)
endforeach()
viscon_app_error(validate_huge_obstacle 2 "world.obstacles[0].polygon ('table')[1][0]: got 1e300"
                 validate ${data}/scene_huge_obstacle.yaml)
foreach(cmd validate plan)
  viscon_app_error(${cmd}_start_in_obstacle 2 "uncertainty.start: the start ball"
                   ${cmd} ${PROJECT_SOURCE_DIR}/tests/planning/data/start_in_obstacle.yaml)
endforeach()
# Outputs: checked before the work, written all or nothing.
add_test(NAME app_outputs_checked_first COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         -DSCENE=${sim_data}/fig3.yaml -DPLAN=${sim_data}/fig3_vision.json
         -DTASK=${PROJECT_SOURCE_DIR}/examples/servo_vision_force.yaml
         -DBAD_GOAL_SCENE=${PROJECT_SOURCE_DIR}/tests/planning/data/goal_in_free_space.yaml
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/outputs
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.cmake)
# SIGINT and SIGTERM: exit 130, what was done, no output left. The simulate run lasts past
# 5 s so that its progress line (stderr is not a terminal) shows an estimate of the time left.
set(interrupt ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh)
set(iout ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
add_test(NAME app_interrupt_simulate COMMAND sh ${interrupt} ${iout}/simulate INT 7
         "interrupted after" -- ${viscon_exe} simulate ${fig3_sim} --trials 100000000 --seed 1
         --json ${iout}/simulate/r.json --svg ${iout}/simulate/r.svg)
set_tests_properties(app_interrupt_simulate PROPERTIES TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "left\n.*stopped with 130")
add_test(NAME app_interrupt_plan COMMAND sh ${interrupt} ${iout}/plan TERM 3
         "while planning covered_hole" -- ${viscon_exe} plan
         ${PROJECT_SOURCE_DIR}/tests/planning/data/covered_hole.yaml -q --directions 3600
         --json ${iout}/plan/p.json --svg ${iout}/plan/p.svg)
add_test(NAME app_interrupt_demo COMMAND sh ${interrupt} ${iout}/demo INT 3
         "while running the demo's phase" -- ${viscon_exe} demo --out ${iout}/demo/report -q)
set_tests_properties(app_interrupt_plan app_interrupt_demo PROPERTIES TIMEOUT 60)
# The physics world without offscreen rendering (EGL finds no vendor library): exit 2
# saying why, as docs/CLI.md states; the geometric image model runs without it.
viscon_app_error(simulate_physics_without_egl 2 "rendered images need offscreen rendering"
                 simulate ${fig3_sim} --trials 2 --seed 1 --world physics)
set_tests_properties(app_simulate_physics_without_egl PROPERTIES
                     ENVIRONMENT __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json)
# Servo lengths stay in the work cell's scale: no reach test or message with an infinity.
viscon_app_error(servo_huge_tool 2 "task tool.point: got (0, 0, 1e+300); expected coordinates of magnitude at most 100"
                 servo ${data}/servo_huge_tool.yaml --world kinematic)
viscon_app_error(validate_goal_in_free_space 2 "goal.edge: the goal edge from (-0.05, 0.6) to (0.05, 0.6) does not lie on one C-obstacle edge"
                 validate ${PROJECT_SOURCE_DIR}/tests/planning/data/goal_in_free_space.yaml)
# No command overwrites what it reads.
viscon_app_error(plan_output_is_the_scene 2 "is the scene (an input)"
                 plan ${PROJECT_SOURCE_DIR}/examples/fig3.yaml -q --svg ${PROJECT_SOURCE_DIR}/examples/fig3.yaml)
# A rendered image wider than OpenGL guarantees is refused (MuJoCo would wait for a key).
viscon_app_error(simulate_physics_too_wide 2 "camera.pixels: 16777216; rendered images are at most 16384 pixels wide"
                 simulate ${data}/scene_wide_camera.yaml --plan ${sim_data}/fig3_vision.json
                 --trials 1 --seed 1 --world physics)
# --timeout T ends `plan` within T + 1 s of wall clock on a scene whose backprojections each
# take longer than T (the deadline is checked inside the arrangements' sweeps). A wall-clock
# check: `make asan` skips it (the sanitizers stretch reading that scene to minutes).
add_test(NAME app_plan_timeout_large_scene
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_timeout.sh ${viscon_exe}
         ${CMAKE_CURRENT_BINARY_DIR}/timeout 3 1)
set_tests_properties(app_plan_timeout_large_scene PROPERTIES TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "within the budget")
# A budget shorter than reading that scene and building its configuration space (about
# 1.5 s): the command still ends within it (apps/viscon/interrupt.h, Deadline), with the
# timeout status and nothing written.
add_test(NAME app_plan_timeout_while_reading
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_timeout.sh ${viscon_exe}
         ${CMAKE_CURRENT_BINARY_DIR}/timeout_reading 0.4 1)
set_tests_properties(app_plan_timeout_while_reading PROPERTIES TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "within the budget")
# `viscon sweep` and `viscon sweep merge`: shards against the unsharded run, resume, SIGINT,
# a record against `viscon plan` + `viscon simulate`, and bad input.
add_test(NAME app_sweep COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.sh ${viscon_exe}
         ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_small.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep)
set_tests_properties(app_sweep PROPERTIES TIMEOUT 300)
# scripts/slurm/sweep.sbatch on a single-node Slurm the test starts itself (munged, slurmctld,
# slurmd on localhost): the array's shards and the dependent merge give the unsharded run.
add_test(NAME app_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm.sh ${viscon_exe}
         ${PROJECT_SOURCE_DIR}/scripts/slurm/sweep.sbatch
         ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_small.yaml ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(app_slurm PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED: ")
