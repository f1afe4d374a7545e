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
viscon_simulate_error(zero_trials "--trials: expected a positive number" ${fig3_args} --trials 0)
viscon_simulate_error(negative_trials "--trials: expected a positive number" ${fig3_args} --trials -5)
viscon_simulate_error(unknown_world "unknown world 'moon'" ${fig3_args} --trials 10 --world moon)
viscon_simulate_error(unknown_images "unknown image model 'sonar'" ${fig3_args} --trials 10
                      --world physics --images sonar)
# The physics world runs the fig3 plan (vision, rendered images) with every trial succeeding.
add_test(NAME app_simulate_physics COMMAND ${CMAKE_COMMAND} -DEXE=${viscon_exe}
         "-DARGS=simulate;${sim_data}/fig3.yaml;--plan;${sim_data}/fig3_vision.json;--seed;3;--trials;6;--world;physics;-q"
         -DEXPECT_RC=0 "-DEXPECT_MESSAGE=6 successes (100.00 %)"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
viscon_simulate_error(bad_inflate "--inflate" ${fig3_args} --trials 10 --inflate 0)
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
