# Unit, property, round-trip and validation tests. Labels: unit, validation, packaging.
include(GoogleTest)

# Reference data live beside the repository (../shared/refdata); tests that need them skip
# with a message when the folder is absent.
get_filename_component(PLANING_REFDATA_DIR "${PROJECT_SOURCE_DIR}/../shared/refdata" ABSOLUTE)

function(planing_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PLANING_REFDATA_DIR="${PLANING_REFDATA_DIR}"
    PLANING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLANING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  planing_configure_target(${name})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

# An end-to-end test of a tool: runs it with ARGS, checks the exit CODE, that stderr matches
# STDERR_REGEX (when given), that EXPECT_FILES exist and ABSENT_FILES do not; OUT is cleaned
# first. SETUP / REQUIRES name ctest fixtures (a test that writes what another one reads).
function(planing_add_cli_test name)
  cmake_parse_arguments(ARG "" "TOOL;OUT;CODE;STDERR_REGEX;STDERR_NOT_REGEX;CONTENT_FILE;CONTENT_REGEX;SETUP;REQUIRES"
                        "ARGS;EXPECT_FILES;ABSENT_FILES" ${ARGN})
  set(regex_define "")
  if(DEFINED ARG_STDERR_REGEX)
    list(APPEND regex_define "-DSTDERR_REGEX=${ARG_STDERR_REGEX}")
  endif()
  if(DEFINED ARG_STDERR_NOT_REGEX)
    list(APPEND regex_define "-DSTDERR_NOT_REGEX=${ARG_STDERR_NOT_REGEX}")
  endif()
  if(DEFINED ARG_CONTENT_FILE)
    list(APPEND regex_define "-DCONTENT_FILE=${ARG_CONTENT_FILE}" "-DCONTENT_REGEX=${ARG_CONTENT_REGEX}")
  endif()
  # The lists stay single quoted arguments: run_and_check.cmake splits them itself.
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DCLEAN_DIR=${ARG_OUT} -DEXPECT_CODE=${ARG_CODE}
                   "-DCOMMAND=$<TARGET_FILE:${ARG_TOOL}>;${ARG_ARGS}"
                   "-DEXPECT_FILES=${ARG_EXPECT_FILES}" "-DABSENT_FILES=${ARG_ABSENT_FILES}" ${regex_define}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_check.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit)
  if(ARG_SETUP)
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${ARG_SETUP})
  endif()
  if(ARG_REQUIRES)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${ARG_REQUIRES})
  endif()
endfunction()


planing_add_test(test_conventions SOURCES libsim/test_conventions.cpp LIBS libsim)
planing_add_test(test_integrator SOURCES libsim/test_integrator.cpp LIBS libsim GTest::gmock)
planing_add_test(test_svg_plot SOURCES libsim/test_svg_plot.cpp LIBS libsim)
planing_add_test(test_table_io SOURCES libsim/test_table_io.cpp LIBS libsim GTest::gmock ZLIB::ZLIB)
planing_add_test(test_hydro_model SOURCES libsim/test_hydro_model.cpp LIBS libsim GTest::gmock)
planing_add_test(test_vessel_io SOURCES libsim/test_vessel_io.cpp LIBS libsim GTest::gmock)
planing_add_test(test_force_modules SOURCES libsim/test_force_modules.cpp libsim/modules/constant_force.cpp
                 LIBS libsim GTest::gmock)
planing_add_test(test_track_metrics SOURCES libsim/test_track_metrics.cpp LIBS libsim)
planing_add_test(test_seakeeping_metrics SOURCES libsim/test_seakeeping_metrics.cpp LIBS libsim)
planing_add_test(test_dynamics SOURCES libsim/test_dynamics.cpp LIBS libsim)
planing_add_test(test_simulator_analytic SOURCES libsim/test_simulator_analytic.cpp LIBS libsim)
# The layers of libfit (libfit/CMakeLists.txt): each includes only its own and those below it.
add_test(NAME libfit.layers COMMAND ${CMAKE_COMMAND} -DLIBFIT_DIR=${PROJECT_SOURCE_DIR}/libfit
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/libfit/check_layers.cmake)
set_tests_properties(libfit.layers PROPERTIES LABELS unit)
# The layers of libsim (libsim/CMakeLists.txt), and the private headers out of reach of the
# tools and tests; the second test plants a bad include in a copy and needs the check to fail.
add_test(NAME libsim.layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/libsim/check_layers.cmake)
add_test(NAME libsim.layers.planted_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layers_planted
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/libsim/check_layers_planted.cmake)
set_tests_properties(libsim.layers libsim.layers.planted_include PROPERTIES LABELS unit)
planing_add_test(test_harmonic_analysis SOURCES libfit/test_harmonic_analysis.cpp LIBS libfit)
planing_add_test(test_campaign_io SOURCES libfit/test_campaign_io.cpp LIBS libfit GTest::gmock ZLIB::ZLIB)

add_subdirectory(packaging)

planing_add_test(test_kvlcc2_marin SOURCES validation/test_kvlcc2_marin.cpp LIBS libsim LABEL validation)
planing_add_test(test_mariner SOURCES validation/test_mariner.cpp LIBS libsim LABEL validation)
planing_add_test(test_manoeuvres SOURCES libsim/test_manoeuvres.cpp LIBS libsim GTest::gmock)
planing_add_test(test_captive SOURCES libsim/test_captive.cpp LIBS libsim)
planing_add_test(test_manoeuvre_io SOURCES libsim/test_manoeuvre_io.cpp LIBS libsim GTest::gmock)

# planing-seakeeping end to end: Fridsma's model A in calm water gives the validated running
# trim (test_fridsma_calm_water's table: 2.74 deg with the Keuning defaults of the hull file);
# in G13's case 15 it gives the heave double amplitude of test_strip_seakeeping (0.0598 m, the
# library's run of the same case); bad flags name the flag.
set(sk_out ${CMAKE_CURRENT_BINARY_DIR}/cli_seakeeping)
set(fridsma_a ${PROJECT_SOURCE_DIR}/vessels/hulls/fridsma_20deg_model_a.yaml)
planing_add_cli_test(cli.seakeeping.calm_fridsma_a TOOL planing-seakeeping OUT ${sk_out}/calm CODE 0
  ARGS --hull ${fridsma_a} --speed-length-ratio 4 --output ${sk_out}/calm --quiet
  EXPECT_FILES ${sk_out}/calm/metrics.json ${sk_out}/calm/lift_distribution.csv ${sk_out}/calm/lift_distribution.svg
  CONTENT_FILE ${sk_out}/calm/metrics.json CONTENT_REGEX "\"running_trim_deg\": 2\\.74[0-9]*,")
planing_add_cli_test(cli.seakeeping.regular_case15_fridsma_a TOOL planing-seakeeping OUT ${sk_out}/regular CODE 0
  ARGS --hull ${fridsma_a} --speed-length-ratio 4 --waves regular --wave-height-m 0.0507492 --wave-length-m 4.572
       --duration-s 18 --output ${sk_out}/regular --quiet
  EXPECT_FILES ${sk_out}/regular/metrics.json ${sk_out}/regular/seakeeping.csv ${sk_out}/regular/seakeeping.svg
  CONTENT_FILE ${sk_out}/regular/metrics.json CONTENT_REGEX "\"heave_double_amplitude_m\": 0\\.059[78][0-9]*,")
foreach(case
    "duration_short|--speed-mps;4;--waves;regular;--wave-height-m;0.025;--wave-length-m;2.3;--duration-s;5|--duration-s: expected a duration in \\[[0-9.]+, 100000\\] s \\(15 encounter periods of transient and 10 whole encounters to analyse"
    "both_speeds|--speed-mps;4;--speed-length-ratio;4|--speed-mps or --speed-length-ratio: expected exactly one, got both"
    "height_in_calm|--speed-mps;4;--wave-height-m;0.02|--wave-height-m: expected only with --waves regular, got --waves calm"
    "wave_too_long|--speed-mps;4;--waves;regular;--wave-height-m;0.02;--wave-length-m;500;--duration-s;5|--wave-length-m: expected a wave length in \\[0\\.2286, 114\\.3\\] m \\(0\\.2 to 100 hull lengths\\), got 500"
    "jonswap_gamma_with_pm|--speed-mps;4;--waves;irregular;--significant-height-m;0.05;--peak-period-s;1.5;--peak-enhancement;2;--duration-s;5|--peak-enhancement: expected only with --spectrum jonswap, got --spectrum pm"
    "sections|--speed-mps;4;--sections;2|--sections: expected a number of strips in \\[4, 1000\\]")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  string(FIND "${case}" "|" first)
  math(EXPR rest_start "${first} + 1")
  string(SUBSTRING "${case}" ${rest_start} -1 rest)
  string(FIND "${rest}" "|" second)
  string(SUBSTRING "${rest}" 0 ${second} args)
  math(EXPR regex_start "${second} + 1")
  string(SUBSTRING "${rest}" ${regex_start} -1 regex)
  planing_add_cli_test(cli.seakeeping.bad.${what} TOOL planing-seakeeping OUT ${sk_out}/bad_${what} CODE 2
    ARGS --hull ${fridsma_a} ${args} --output ${sk_out}/bad_${what}
    STDERR_REGEX "${regex}" ABSENT_FILES ${sk_out}/bad_${what})
endforeach()
if(TARGET planing_seakeeping_outputs)
  planing_add_test(test_seakeeping_outputs SOURCES tools/test_seakeeping_outputs.cpp LIBS planing_seakeeping_outputs)
endif()

# The simulation tool end to end: a manoeuvre file in, CSV, SVG and JSON out; bad input gets
# exit code 2 with a located message and writes nothing.
set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate)
planing_add_cli_test(cli.simulate.turning_from_file TOOL planing-simulate OUT ${sim_out}/turning CODE 0
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml
       --manoeuvre-file ${PROJECT_SOURCE_DIR}/manoeuvres/kvlcc2_turning_35_fullscale.yaml --output ${sim_out}/turning
  EXPECT_FILES ${sim_out}/turning/metrics.json ${sim_out}/turning/turning_circle.csv
               ${sim_out}/turning/turning_circle_track.svg ${sim_out}/turning/turning_circle_time.svg)
planing_add_cli_test(cli.simulate.bad_manoeuvre_file TOOL planing-simulate OUT ${sim_out}/bad CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml
       --manoeuvre-file ${CMAKE_CURRENT_SOURCE_DIR}/data/manoeuvres/bad_side.yaml --output ${sim_out}/bad
  STDERR_REGEX "bad_side\\.yaml:3: col 7: side: expected one of starboard, port, got 'portside'"
  ABSENT_FILES ${sim_out}/bad/metrics.json)
planing_add_cli_test(cli.simulate.rudder_beyond_limit TOOL planing-simulate OUT ${sim_out}/limit CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml --rudder-deg 45 --output ${sim_out}/limit
  STDERR_REGEX "rudder angle 45\\.0+ deg exceeds the steering gear's limit of 35\\.0+ deg")
planing_add_cli_test(cli.simulate.zero_rudder_approach TOOL planing-simulate OUT ${sim_out}/zero CODE 0
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/mariner.yaml --manoeuvre zigzag --rudder-deg 10 --approach zero-rudder
       --output ${sim_out}/zero
  EXPECT_FILES ${sim_out}/zero/metrics.json ${sim_out}/zero/zigzag.csv)
planing_add_cli_test(cli.simulate.bad_approach TOOL planing-simulate OUT ${sim_out}/bad_approach CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/mariner.yaml --approach settled --output ${sim_out}/bad_approach
  STDERR_REGEX "--approach: expected trimmed or zero-rudder, got 'settled'"
  ABSENT_FILES ${sim_out}/bad_approach/metrics.json)
planing_add_test(test_virtual_tank SOURCES libfit/test_virtual_tank.cpp LIBS libfit GTest::gmock)
planing_add_test(test_fit_outcome SOURCES libfit/test_fit_outcome.cpp LIBS libfit GTest::gmock)
planing_add_test(test_fit_model SOURCES libfit/test_fit_model.cpp LIBS libfit GTest::gmock)
# The fit's output folder read back and compared with the fit.
planing_add_test(test_fit_output SOURCES libfit/test_fit_output.cpp LIBS libfit GTest::gmock nlohmann_json::nlohmann_json)
# FitCampaign's stages on hand-made problems (their private header, libfit/src/regression).
planing_add_test(test_fit_stages SOURCES libfit/test_fit_stages.cpp LIBS libfit GTest::gmock)
target_include_directories(test_fit_stages PRIVATE ${PROJECT_SOURCE_DIR}/libfit/src)
# planing-fit end to end on damaged copies of a virtual-tank campaign (the tool runs as a user runs it).
planing_add_test(test_fit_tool SOURCES libfit/test_fit_tool.cpp LIBS libfit GTest::gmock nlohmann_json::nlohmann_json)
target_compile_definitions(test_fit_tool PRIVATE PLANING_FIT_TOOL="$<TARGET_FILE:planing-fit>")
add_dependencies(test_fit_tool planing-fit)
target_include_directories(test_fit_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
planing_add_test(test_harmonic_csv SOURCES libfit/test_harmonic_csv.cpp LIBS libfit GTest::gmock)
target_compile_definitions(test_harmonic_csv PRIVATE PLANING_FIT_TOOL="$<TARGET_FILE:planing-fit>")
add_dependencies(test_harmonic_csv planing-fit)
planing_add_test(test_fit_round_trip SOURCES libfit/test_fit_round_trip.cpp LIBS libfit LABEL validation)
planing_add_test(test_strip_campaign_fit SOURCES libfit/test_strip_campaign_fit.cpp LIBS libfit)

# The virtual tank and the fitting tool end to end: a campaign written from a test matrix,
# fitted with a model file; the coefficient file must load in the simulator (it is run on it).
set(tank_out ${CMAKE_CURRENT_BINARY_DIR}/cli_tank)
planing_add_cli_test(cli.tank.linear_campaign TOOL planing-virtual-tank OUT ${tank_out} CODE 0 SETUP linear_campaign
  STDERR_REGEX "^$"
  ARGS --quiet --matrix ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_matrix.yaml --output ${tank_out}/campaign
  EXPECT_FILES ${tank_out}/campaign/campaign.yaml ${tank_out}/campaign/runs.csv ${tank_out}/campaign/runs/R0001.csv.gz)
# The virtual tank on the strip-theory module (captive mode): the campaign is written with its
# conditions; the captive forces themselves are checked in test_strip_module (against
# StripModel::Evaluate, and no side force when held straight).
planing_add_cli_test(cli.tank.strip_campaign TOOL planing-virtual-tank OUT ${tank_out}/strip CODE 0
  ARGS --quiet --matrix ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/strip_matrix.yaml --output ${tank_out}/strip
  EXPECT_FILES ${tank_out}/strip/campaign.yaml ${tank_out}/strip/runs.csv ${tank_out}/strip/runs/R0003.csv.gz
  CONTENT_FILE ${tank_out}/strip/runs.csv CONTENT_REGEX "R0002,static_drift,3\\.985[0-9]*,0\\.0486[0-9]*,2\\.74,0,4,")
planing_add_cli_test(cli.fit.linear_campaign TOOL planing-fit OUT ${tank_out}/fit CODE 0
  REQUIRES linear_campaign SETUP linear_fit
  ARGS --quiet --campaign ${tank_out}/campaign --model ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_model.yaml
       --output ${tank_out}/fit
  EXPECT_FILES ${tank_out}/fit/coefficients.yaml ${tank_out}/fit/fit_summary.json ${tank_out}/fit/report.md
               ${tank_out}/fit/measured_vs_fitted.svg)
planing_add_cli_test(cli.simulate.fitted_coefficients TOOL planing-simulate OUT ${tank_out}/stability CODE 0
  REQUIRES linear_fit
  ARGS --vessel ${tank_out}/fit/coefficients.yaml --manoeuvre stability --output ${tank_out}/stability
  EXPECT_FILES ${tank_out}/stability/metrics.json)
planing_add_cli_test(cli.fit.missing_campaign TOOL planing-fit OUT ${tank_out}/nofit CODE 2
  ARGS --campaign ${tank_out}/no_such_campaign --output ${tank_out}/nofit
  STDERR_REGEX "--campaign '[^']*no_such_campaign': expected a readable folder, got nothing at that path"
  ABSENT_FILES ${tank_out}/nofit/coefficients.yaml)
planing_add_test(test_model233_campaign SOURCES validation/test_model233_campaign.cpp LIBS libfit LABEL validation)
planing_add_test(test_hmri_kvlcc2 SOURCES validation/test_hmri_kvlcc2.cpp LIBS libfit GTest::gmock nlohmann_json::nlohmann_json LABEL validation)
target_compile_definitions(test_hmri_kvlcc2 PRIVATE PLANING_FIT_TOOL="$<TARGET_FILE:planing-fit>")
add_dependencies(test_hmri_kvlcc2 planing-fit)
target_include_directories(test_hmri_kvlcc2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
planing_add_test(test_kvlcc2_synthetic_pmm SOURCES validation/test_kvlcc2_synthetic_pmm.cpp LIBS libfit nlohmann_json::nlohmann_json LABEL validation)
target_compile_definitions(test_kvlcc2_synthetic_pmm PRIVATE PLANING_FIT_TOOL="$<TARGET_FILE:planing-fit>")
add_dependencies(test_kvlcc2_synthetic_pmm planing-fit)
planing_add_test(test_trial_io SOURCES libsim/test_trial_io.cpp LIBS libsim GTest::gmock)

# The comparison tool: the Voyager summary against the 1:10 model 233, and a bad trial file.
set(compare_out ${CMAKE_CURRENT_BINARY_DIR}/cli_compare)
planing_add_cli_test(cli.compare.voyager_summary TOOL planing-compare OUT ${compare_out}/voyager CODE 0
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml --full-scale-length-m 15.1
       --trial-summary ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml --output ${compare_out}/voyager
  EXPECT_FILES ${compare_out}/voyager/comparison.json ${compare_out}/voyager/comparison.md
               ${compare_out}/voyager/track_overlay.svg ${compare_out}/voyager/time_histories.svg)
# Both steering models of model 233 against every Voyager anchor, with a small prediction band
# (4 samples: the test checks the report's shape and verdicts, the main job runs the real band).
planing_add_cli_test(cli.compare.voyager_two_steering_models_band TOOL planing-compare OUT ${compare_out}/voyager_band CODE 0
  ARGS --quiet --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_rudders.yaml
       --estimates ${PROJECT_SOURCE_DIR}/vessels/model233_estimates.yaml
       --estimates ${PROJECT_SOURCE_DIR}/vessels/model233_rudders_estimates.yaml --monte-carlo 4 --threads 1
       --full-scale-length-m 15.1 --trial-summary ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml
       --output ${compare_out}/voyager_band
  EXPECT_FILES ${compare_out}/voyager_band/comparison.md ${compare_out}/voyager_band/track_overlay.svg
  CONTENT_FILE ${compare_out}/voyager_band/comparison.json
  CONTENT_REGEX "\"metric\": \"largest_rate_of_turn_degps\",[^}]*\"p05\": [-0-9.e+]+,[^}]*\"p50\": [-0-9.e+]+,[^}]*\"p95\": [-0-9.e+]+,[^}]*\"run\": \"direct_spiral\",[^}]*\"simulated\": [0-9.e+]+,[^}]*\"verdict\": \"outside \\(below the band")
# Two vessels of one name (a reference model and a fit written from it): each column and label
# names its file.
planing_add_cli_test(cli.compare.vessels_of_one_name TOOL planing-compare OUT ${compare_out}/same_name CODE 0
  ARGS --quiet --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml
       --vessel ${PROJECT_SOURCE_DIR}/pmm_data/../vessels/model233_reference.yaml --full-scale-length-m 15.1
       --trial-summary ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml --output ${compare_out}/same_name
  CONTENT_FILE ${compare_out}/same_name/comparison.md
  CONTENT_REGEX "\\| Delft model 233 planing craft \\(reference model\\) \\([^)]*/vessels/model233_reference\\.yaml\\): simulated \\|.*\\| Delft model 233 planing craft \\(reference model\\) \\([^)]*/pmm_data/\\.\\./vessels/model233_reference\\.yaml\\): simulated \\|")
planing_add_cli_test(cli.compare.band_without_parameters TOOL planing-compare OUT ${compare_out}/no_band CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml --monte-carlo 10 --full-scale-length-m 15.1
       --trial-summary ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml --output ${compare_out}/no_band
  STDERR_REGEX "--monte-carlo: expected uncertain parameters \\(--estimates FILE and/or --vary NAME=LOWER:UPPER\\), got none"
  ABSENT_FILES ${compare_out}/no_band)
planing_add_cli_test(cli.compare.estimates_per_vessel TOOL planing-compare OUT ${compare_out}/estimates_count CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_rudders.yaml
       --vessel ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml
       --estimates ${PROJECT_SOURCE_DIR}/vessels/model233_estimates.yaml --estimates ${PROJECT_SOURCE_DIR}/vessels/model233_estimates.yaml
       --full-scale-length-m 15.1 --trial-summary ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml
       --output ${compare_out}/estimates_count
  STDERR_REGEX "--estimates: expected one file for every --vessel or one per --vessel \\(3\\), got 2"
  ABSENT_FILES ${compare_out}/estimates_count)
planing_add_cli_test(cli.compare.track_with_a_gap TOOL planing-compare OUT ${compare_out}/gap CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml
       --trial-track ${CMAKE_CURRENT_SOURCE_DIR}/data/trials/track_with_gap.csv --output ${compare_out}/gap
  STDERR_REGEX "track_with_gap\\.csv:8: t_s: expected no gap longer than .* got a gap of 3\\.0+ s"
  ABSENT_FILES ${compare_out}/gap/comparison.json)
planing_add_test(test_calibration SOURCES libsim/test_calibration.cpp LIBS libsim GTest::gmock)
planing_add_test(test_trial_anchors SOURCES libsim/test_trial_anchors.cpp LIBS libsim GTest::gmock)
planing_add_test(test_momentum_waterjet SOURCES libsim/test_momentum_waterjet.cpp LIBS libsim GTest::gmock)
planing_add_test(test_equilibrium SOURCES libsim/test_equilibrium.cpp LIBS libsim GTest::gmock)
planing_add_test(test_imo_criteria SOURCES libsim/test_imo_criteria.cpp LIBS libsim GTest::gmock)

# Planing strip theory (DESIGN.md section 8): hull sections and files, waves, the sectional
# model, calm-water attitude and calibration, added-mass estimates.
planing_add_test(test_strip_hull SOURCES libsim/strip/test_strip_hull.cpp LIBS libsim GTest::gmock)
planing_add_test(test_strip_waves SOURCES libsim/strip/test_strip_waves.cpp LIBS libsim)
planing_add_test(test_strip_model SOURCES libsim/strip/test_strip_model.cpp LIBS libsim)
planing_add_test(test_strip_calm_water SOURCES libsim/strip/test_strip_calm_water.cpp LIBS libsim)
planing_add_test(test_strip_transom SOURCES libsim/strip/test_strip_transom.cpp LIBS libsim)
planing_add_test(test_strip_reference_cases SOURCES libsim/strip/test_strip_reference_cases.cpp LIBS libsim)
planing_add_test(test_strip_linearised SOURCES libsim/strip/test_strip_linearised.cpp LIBS libsim)
planing_add_test(test_strip_module SOURCES libsim/strip/test_strip_module.cpp LIBS libsim GTest::gmock)
planing_add_test(test_strip_turn SOURCES libsim/strip/test_strip_turn.cpp LIBS libsim)
planing_add_test(test_fridsma_calm_water SOURCES validation/test_fridsma_calm_water.cpp LIBS libsim LABEL validation)
planing_add_test(test_strip_seakeeping SOURCES validation/test_strip_seakeeping.cpp LIBS libsim LABEL validation)
if(TARGET planing_tools_common)
  # The tools' output writer, and the tools run as processes (interrupts, a full disk).
  planing_add_test(test_output_folder SOURCES tools/test_output_folder.cpp LIBS planing_tools_common GTest::gmock)
  target_compile_definitions(test_output_folder PRIVATE PLANING_FIT="$<TARGET_FILE:planing-fit>"
                             PLANING_SIMULATE="$<TARGET_FILE:planing-simulate>"
                             PLANING_VIRTUAL_TANK="$<TARGET_FILE:planing-virtual-tank>")
  add_dependencies(test_output_folder planing-fit planing-simulate planing-virtual-tank)
endif()
# planing-virtual-tank and planing-fit end to end, checked for values against the true model.
planing_add_test(test_fit_tank_values SOURCES tools/test_fit_tank_values.cpp LIBS libfit nlohmann_json::nlohmann_json)
target_compile_definitions(test_fit_tank_values PRIVATE PLANING_FIT="$<TARGET_FILE:planing-fit>"
                           PLANING_VIRTUAL_TANK="$<TARGET_FILE:planing-virtual-tank>")
add_dependencies(test_fit_tank_values planing-fit planing-virtual-tank)
planing_add_test(test_input_safety SOURCES libsim/test_input_safety.cpp LIBS libfit GTest::gmock ZLIB::ZLIB)

# The uncertainty engine (libsim/uncertainty): samples, the fit covariance, Monte Carlo against
# first order, threads, shards, failures, IMO criteria.
planing_add_test(test_uncertainty SOURCES libsim/test_uncertainty.cpp LIBS libsim GTest::gmock)

# The Monte Carlo mode of planing-simulate and planing-merge end to end.
set(mc_out ${CMAKE_CURRENT_BINARY_DIR}/cli_montecarlo)
set(mc_linear --vessel ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_craft.yaml --manoeuvre stability --speed-mps 3
    --covariance ${CMAKE_CURRENT_SOURCE_DIR}/data/uncertainty/linear_craft_fit_summary.json --monte-carlo 20)
planing_add_cli_test(cli.montecarlo.linear_craft TOOL planing-simulate OUT ${mc_out}/linear CODE 0
  ARGS ${mc_linear} --output ${mc_out}/linear
  # The folder the files are in, not the staging folder they were written to first.
  STDERR_REGEX "planing-simulate: wrote [^\n]*cli_montecarlo/linear \\(4 files\\)"
  STDERR_NOT_REGEX "planingkit-staging"
  EXPECT_FILES ${mc_out}/linear/distribution.json ${mc_out}/linear/sensitivity.json ${mc_out}/linear/samples.csv
               ${mc_out}/linear/uncertainty.md)
planing_add_cli_test(cli.montecarlo.covariance_alone TOOL planing-simulate OUT ${mc_out}/alone CODE 2
  ARGS --vessel ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_craft.yaml --manoeuvre stability
       --covariance ${CMAKE_CURRENT_SOURCE_DIR}/data/uncertainty/linear_craft_fit_summary.json --output ${mc_out}/alone
  STDERR_REGEX "--covariance: expected it with --monte-carlo N, got it alone"
  ABSENT_FILES ${mc_out}/alone/metrics.json ${mc_out}/alone/distribution.json)
planing_add_cli_test(cli.montecarlo.summary_of_another_vessel TOOL planing-simulate OUT ${mc_out}/other CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/mariner.yaml --manoeuvre stability --monte-carlo 10
       --covariance ${CMAKE_CURRENT_SOURCE_DIR}/data/uncertainty/linear_craft_fit_summary.json --output ${mc_out}/other
  STDERR_REGEX "linear_craft_fit_summary\\.json: parameters\\[[0-9]\\]: expected a hull coefficient of vessel"
  ABSENT_FILES ${mc_out}/other/distribution.json)
planing_add_cli_test(cli.montecarlo.bad_range TOOL planing-simulate OUT ${mc_out}/range CODE 2
  ARGS --vessel ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml --monte-carlo 10 --vary damping.kappa_roll=0.5:-0.5
       --output ${mc_out}/range
  STDERR_REGEX "uncertain parameter damping\\.kappa_roll: expected finite bounds with lower < upper, got 0\\.5:-0\\.5"
  ABSENT_FILES ${mc_out}/range/distribution.json)
planing_add_cli_test(cli.montecarlo.bad_shard TOOL planing-simulate OUT ${mc_out}/shard CODE 2
  ARGS ${mc_linear} --shard 4/4 --output ${mc_out}/shard
  STDERR_REGEX "--shard: expected K/N with 0 <= K < N \\(shard K of N, counted from 0\\), got '4/4'"
  ABSENT_FILES ${mc_out}/shard/shard.json)
foreach(k 0 1)
  planing_add_cli_test(cli.montecarlo.shard_${k} TOOL planing-simulate OUT ${mc_out}/shard_${k} CODE 0 SETUP mc_shards
    ARGS ${mc_linear} --shard ${k}/2 --output ${mc_out}/shard_${k}
    EXPECT_FILES ${mc_out}/shard_${k}/shard.json ${mc_out}/shard_${k}/tasks.bin ABSENT_FILES ${mc_out}/shard_${k}/distribution.json)
endforeach()
planing_add_cli_test(cli.merge.two_shards TOOL planing-merge OUT ${mc_out}/merged CODE 0 REQUIRES mc_shards
  ARGS ${mc_out}/shard_1 ${mc_out}/shard_0 --output ${mc_out}/merged
  EXPECT_FILES ${mc_out}/merged/distribution.json ${mc_out}/merged/sensitivity.json ${mc_out}/merged/samples.csv)
planing_add_cli_test(cli.merge.missing_shard TOOL planing-merge OUT ${mc_out}/half CODE 2 REQUIRES mc_shards
  ARGS ${mc_out}/shard_0 --output ${mc_out}/half
  STDERR_REGEX "expected all 2 shards of the study, got none for shard 1/2"
  ABSENT_FILES ${mc_out}/half/distribution.json)
planing_add_cli_test(cli.merge.not_a_shard TOOL planing-merge OUT ${mc_out}/notshard CODE 2
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/uncertainty --output ${mc_out}/notshard
  STDERR_REGEX "uncertainty/shard\\.json: cannot open"
  ABSENT_FILES ${mc_out}/notshard/distribution.json)
# The study's central run is the plain run: same metric names and values as metrics.json.
add_test(NAME cli.montecarlo.central_is_the_plain_run
         COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:planing-simulate> -DOUT=${mc_out}/central
                 "-DARGS=--vessel;${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml;--manoeuvre;imo;--speed-kn;15.5;--full-scale-length-m;320"
                 "-DMC_ARGS=--monte-carlo;4;--vary;hull.Nr.scale=0.9:1.1"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_uncertainty_central.cmake)
set_tests_properties(cli.montecarlo.central_is_the_plain_run PROPERTIES LABELS unit)

# Batch studies on a cluster: a real single-node Slurm cluster started by the test in a
# scratch folder (the shipped sbatch template as a job array), and the GNU parallel recipe;
# both merged results must equal the one-process run byte for byte. Exit 77 means skipped
# (the programs are missing, or the daemons cannot start without root).
foreach(cluster_test slurm_job_array gnu_parallel)
  add_test(NAME cluster.${cluster_test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/${cluster_test}.sh
                   $<TARGET_FILE:planing-simulate> $<TARGET_FILE:planing-merge> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster.${cluster_test} PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
# Fuzzing of every reader (tests/fuzz): a deterministic driver, built with any compiler,
# runs each target on its seeds and on mutations of them drawn from a fixed seed, within a
# few seconds (label fuzz). Under PLANING_SANITIZE the sanitizers watch it too.
add_executable(fuzz_driver fuzz/fuzz_driver.cpp fuzz/fuzz_targets.cpp)
target_link_libraries(fuzz_driver PRIVATE libfit)
target_compile_definitions(fuzz_driver PRIVATE PLANING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               PLANING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
planing_configure_target(fuzz_driver)
set(fuzz_seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds)
set(fuzz_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(fuzz_seeds_campaign ${fuzz_data}/campaigns/valid_small/campaign.yaml ${fuzz_data}/campaigns/measured_port_signs/campaign.yaml
    ${fuzz_data}/campaigns/hmri_duplicates/campaign.yaml ${PROJECT_SOURCE_DIR}/pmm_data/model233/campaign/campaign.yaml
    ${fuzz_seeds}/campaign_with_runs.txt)
file(GLOB fuzz_run_files ${fuzz_data}/campaigns/*/runs/*.csv)
set(fuzz_seeds_run_csv ${fuzz_run_files} ${fuzz_seeds}/ps01.csv.gz)
file(GLOB fuzz_vessels ${PROJECT_SOURCE_DIR}/vessels/*.yaml ${fuzz_data}/vessels/*.yaml)
list(FILTER fuzz_vessels EXCLUDE REGEX "_estimates\\.yaml$")
set(fuzz_seeds_vessel ${fuzz_vessels} ${fuzz_data}/tank/linear_craft.yaml)
file(GLOB fuzz_manoeuvres ${PROJECT_SOURCE_DIR}/manoeuvres/*.yaml ${fuzz_data}/manoeuvres/*.yaml)
set(fuzz_seeds_manoeuvre ${fuzz_manoeuvres} ${fuzz_seeds}/manoeuvre_all_keys.yaml)
set(fuzz_seeds_test_matrix ${fuzz_data}/tank/linear_matrix.yaml ${fuzz_seeds}/matrix_families.yaml
    ${PROJECT_SOURCE_DIR}/pmm_data/model233/test_matrix.yaml)
set(fuzz_seeds_trial ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml ${fuzz_data}/trials/track_with_gap.csv
    ${fuzz_seeds}/track_zigzag.csv ${fuzz_seeds}/marin_track.dat)
set(fuzz_seeds_estimates ${PROJECT_SOURCE_DIR}/vessels/model233_estimates.yaml)
# Iterations are fixed (the same inputs every run); --max-seconds only guards a slow build.
set(PLANING_FUZZ_ITERATIONS 3000 CACHE STRING "Mutated inputs per fuzz target in the test suite")
foreach(target campaign run_csv vessel manoeuvre test_matrix trial estimates)
  add_test(NAME fuzz.${target}
           COMMAND fuzz_driver ${target} --iterations ${PLANING_FUZZ_ITERATIONS} --seed 20240610 --max-seconds 8
                   --max-input-seconds 10 ${fuzz_seeds_${target}})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
endforeach()

# libFuzzer programs for longer campaigns by hand (Clang only), one per target:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DPLANING_FUZZ_LIBFUZZER=ON
#   build-fuzz/tests/fuzz_vessel -max_total_time=600 -max_len=65536 corpus_dir/ vessels/
if(PLANING_FUZZ_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLANING_FUZZ_LIBFUZZER needs Clang (libFuzzer); the deterministic driver runs with any compiler")
  endif()
  foreach(target campaign run_csv vessel manoeuvre test_matrix trial estimates)
    add_executable(fuzz_${target} fuzz/libfuzzer_main.cpp fuzz/fuzz_targets.cpp)
    target_link_libraries(fuzz_${target} PRIVATE libfit)
    target_compile_definitions(fuzz_${target} PRIVATE PLANING_FUZZ_TARGET="${target}"
                               PLANING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                               PLANING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    planing_configure_target(fuzz_${target})
    # The libraries are instrumented by planing_configure_target; this adds libFuzzer's main.
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# Bad flag values, bad paths and bad trial files: exit 2 naming the flag, the path or the
# file and what is accepted, before any work, and nothing written. Inputs made here from the
# project's files (the vessel with a 5 deg steering gear, trial summaries with one fault each,
# a test matrix that multiplies to 3.2e11 runs) are written into the build folder.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(bad_out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/vessels/kvlcc2_mmg.yaml kvlcc2_text)
string(REPLACE "max_angle_deg: 35" "max_angle_deg: 5" kvlcc2_text "${kvlcc2_text}")
file(WRITE ${gen}/kvlcc2_rudder_limit_5deg.yaml "${kvlcc2_text}")
file(READ ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml voyager_text)
string(REPLACE "steady_turning_diameter_m:" "steady_turning_diamter_m:" text "${voyager_text}")
file(WRITE ${gen}/summary_misspelt_metric.yaml "${text}")
string(REPLACE "value: 150," "value: -150," text "${voyager_text}")
file(WRITE ${gen}/summary_negative_diameter.yaml "${text}")
string(REPLACE "Lpp_m: 15.10" "Lpp_m: 150" text "${voyager_text}")
file(WRITE ${gen}/summary_length_150.yaml "${text}")
file(WRITE ${gen}/a_file.txt "keep\n")
file(WRITE ${gen}/user_folder/notes.txt "keep\n")
file(WRITE ${gen}/system_file.txt "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_matrix.yaml matrix_text)
string(REPLACE "vessel: linear_craft.yaml" "vessel: ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_craft.yaml" matrix_text "${matrix_text}")
file(WRITE ${gen}/matrix_home/matrix.yaml "${matrix_text}")
string(REPLACE "sampling_rate_Hz: 50" "sampling_rate_Hz: 1e9" text "${matrix_text}")
file(WRITE ${gen}/matrix_rate_1e9.yaml "${text}")
set(values "")
foreach(k RANGE 1 200)
  string(APPEND values "${k},")
endforeach()
string(REGEX REPLACE ",$" "" values "${values}")
string(REPLACE "drift_deg: [-6, 6]}" "drift_deg: [${values}], heel_deg: [${values}], rudder_deg: [${values}], trim_deg: [${values}], U_mps: [${values}]}"
       text "${matrix_text}")
string(REPLACE "trim_deg: 4, drift_deg" "drift_deg" text "${text}")
string(REPLACE "static_drift, U_mps: 3.0, draught_m" "static_drift, draught_m" text "${text}")
file(WRITE ${gen}/matrix_5_lists_of_200.yaml "${text}")

set(kvlcc2 ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml)
set(m233 ${PROJECT_SOURCE_DIR}/vessels/model233_reference.yaml)
set(voyager ${PROJECT_SOURCE_DIR}/pmm_data/voyager/turning_trials_summary.yaml)
foreach(case
    "rudder_nan|--vessel;${kvlcc2};--rudder-deg;nan|--rudder-deg: expected a rudder angle in \\(0, 90. deg .*got nan"
    "disturb_v_nan|--vessel;${kvlcc2};--manoeuvre;disturbance;--disturb-v-mps;nan|--disturb-v-mps: expected a finite number, got nan"
    "disturb_phi_720|--vessel;${m233};--manoeuvre;disturbance;--disturb-phi-deg;720|--disturb-phi-deg: expected a heel disturbance in \\(-80, 80\\) deg .*got 720"
    "speed_1e-9|--vessel;${kvlcc2};--speed-mps;1e-9|--speed-mps: expected an approach speed in \\[.*\\] m/s \\(Froude number 0.01 to 5 for L = 7 m\\), got 1e-09"
    "heading_negative|--vessel;${kvlcc2};--manoeuvre;zigzag;--rudder-deg;10;--heading-deg;-10|--heading-deg: expected a switching heading in \\(0, 180\\) deg, got -10"
    "heading_500|--vessel;${kvlcc2};--manoeuvre;zigzag;--rudder-deg;10;--heading-deg;500|--heading-deg: expected a switching heading in \\(0, 180\\) deg, got 500"
    "full_length_0|--vessel;${kvlcc2};--full-scale-length-m;0|--full-scale-length-m: expected a full-scale length in \\[7, 7000\\] m .*got 0"
    "full_length_negative|--vessel;${kvlcc2};--full-scale-length-m;-320|--full-scale-length-m: expected a full-scale length in .*got -320"
    "full_length_nan|--vessel;${kvlcc2};--full-scale-length-m;nan|--full-scale-length-m: expected a finite number, got nan"
    "full_rho_0|--vessel;${kvlcc2};--full-scale-length-m;320;--full-scale-rho-kgpm3;0|--full-scale-rho-kgpm3: expected a water density in \\[900, 1300\\] kg/m\\^3, got 0"
    "imo_rudder_limit_5deg|--vessel;${gen}/kvlcc2_rudder_limit_5deg.yaml;--manoeuvre;imo|--manoeuvre imo: expected a steering gear that reaches the 20 deg of the 20/20 zig-zag, got a limit of 5 deg"
    "system_file_as_vessel|--vessel;${gen}/system_file.txt|system_file\\.txt:1: col 1: expected a mapping .*got a single text of [0-9]+ bytes")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  string(REPLACE "|" "\\;" case_escaped "${case}")
  string(FIND "${case}" "|" first)
  math(EXPR rest_start "${first} + 1")
  string(SUBSTRING "${case}" ${rest_start} -1 rest)
  string(FIND "${rest}" "|" second)
  string(SUBSTRING "${rest}" 0 ${second} args)
  math(EXPR regex_start "${second} + 1")
  string(SUBSTRING "${rest}" ${regex_start} -1 regex)
  planing_add_cli_test(cli.simulate.bad.${what} TOOL planing-simulate OUT ${bad_out}/simulate_${what} CODE 2
    ARGS ${args} --output ${bad_out}/simulate_${what}
    STDERR_REGEX "${regex}" STDERR_NOT_REGEX "root:x"
    ABSENT_FILES ${bad_out}/simulate_${what})
endforeach()

# An output path that cannot hold an output is bad input in every tool, named in the message;
# a file in the way and a folder of somebody else's are left as they are.
set(tool_inputs_planing-simulate --vessel ${kvlcc2})
set(tool_inputs_planing-fit --campaign ${CMAKE_CURRENT_SOURCE_DIR}/data/campaigns/valid_small)
set(tool_inputs_planing-virtual-tank --matrix ${gen}/matrix_home/matrix.yaml)
set(tool_inputs_planing-compare --vessel ${m233} --full-scale-length-m 15.1 --trial-summary ${voyager})
set(tool_inputs_planing-seakeeping --hull ${PROJECT_SOURCE_DIR}/vessels/hulls/fridsma_20deg_model_a.yaml --speed-mps 4)
foreach(tool planing-simulate planing-fit planing-virtual-tank planing-compare planing-seakeeping)
  planing_add_cli_test(cli.output.${tool}.is_a_file TOOL ${tool} OUT ${bad_out}/none CODE 2
    ARGS ${tool_inputs_${tool}} --output ${gen}/a_file.txt
    STDERR_REGEX "--output '[^']*a_file\\.txt': expected a folder, got a regular file, which is left as it is"
    CONTENT_FILE ${gen}/a_file.txt CONTENT_REGEX "^keep\n$")
  planing_add_cli_test(cli.output.${tool}.someone_elses_folder TOOL ${tool} OUT ${bad_out}/none CODE 2
    ARGS ${tool_inputs_${tool}} --output ${gen}/user_folder --overwrite
    STDERR_REGEX "--output '[^']*user_folder': expected a new or empty folder or a previous output of ${tool}, got a folder holding other files \\('notes\\.txt'\\), which are left as they are"
    CONTENT_FILE ${gen}/user_folder/notes.txt CONTENT_REGEX "^keep\n$")
  planing_add_cli_test(cli.output.${tool}.under_proc TOOL ${tool} OUT ${bad_out}/none CODE 2
    ARGS ${tool_inputs_${tool}} --output /proc/planingkit_test
    STDERR_REGEX "--output '/proc/planingkit_test': cannot create a folder beside it")
  planing_add_cli_test(cli.output.${tool}.under_sys TOOL ${tool} OUT ${bad_out}/none CODE 2
    ARGS ${tool_inputs_${tool}} --output /sys/planingkit_test
    STDERR_REGEX "--output '/sys/planingkit_test': cannot create a folder beside it")
endforeach()
planing_add_cli_test(cli.output.matrix_folder_itself TOOL planing-virtual-tank OUT ${bad_out}/none CODE 2
  ARGS --matrix ${gen}/matrix_home/matrix.yaml --output ${gen}/matrix_home --overwrite
  STDERR_REGEX "--output '[^']*matrix_home': expected a folder that holds none of the inputs, got one that holds '[^']*matrix_home/matrix\\.yaml'"
  EXPECT_FILES ${gen}/matrix_home/matrix.yaml)
planing_add_cli_test(cli.output.trailing_slash TOOL planing-virtual-tank OUT ${bad_out}/slash CODE 0
  ARGS --quiet --matrix ${gen}/matrix_home/matrix.yaml --output ${bad_out}/slash/
  EXPECT_FILES ${bad_out}/slash/runs.csv ${bad_out}/slash/.planingkit-output)
planing_add_cli_test(cli.fit.reference_speed_0 TOOL planing-fit OUT ${bad_out}/fit_speed CODE 2
  ARGS --campaign ${CMAKE_CURRENT_SOURCE_DIR}/data/campaigns/valid_small --reference-speed-mps 0 --output ${bad_out}/fit_speed
  STDERR_REGEX "--reference-speed-mps: expected a carriage speed in \\(0, 50. m/s, got 0"
  ABSENT_FILES ${bad_out}/fit_speed)
planing_add_cli_test(cli.tank.matrix_of_3e11_runs TOOL planing-virtual-tank OUT ${bad_out}/huge CODE 2
  ARGS --matrix ${gen}/matrix_5_lists_of_200.yaml --output ${bad_out}/huge
  STDERR_REGEX "matrix_5_lists_of_200\\.yaml:[0-9]+: col [0-9]+: matrix\\[2\\]: expected at most 20000 runs in the whole matrix, got a family of 3\\.2e\\+11 runs .*raise it with --limit matrix_runs="
  ABSENT_FILES ${bad_out}/huge)
planing_add_cli_test(cli.tank.sampling_rate_1e9 TOOL planing-virtual-tank OUT ${bad_out}/rate CODE 2
  ARGS --matrix ${gen}/matrix_rate_1e9.yaml --output ${bad_out}/rate
  STDERR_REGEX "sampling_rate_Hz: expected a sampling rate of at most 10000 Hz, got 1e\\+09 Hz; the limit sampling_rate_Hz = 10000 \\(raise it with --limit sampling_rate_Hz=<larger value>\\)"
  ABSENT_FILES ${bad_out}/rate)
foreach(case
    "misspelt_metric|summary_misspelt_metric.yaml|metrics\\.steady_turning_diamter_m: expected a metric of the turning .*did you mean 'steady_turning_diameter_m'"
    "negative_diameter|summary_negative_diameter.yaml|steady_turning_diameter_m\\.value: expected a positive length, got '-150'"
    "length_150|summary_length_150.yaml|ship\\.Lpp_m: expected the length of the ship compared, 15\\.1 m \\(--full-scale-length-m, within 1 %\\), got 150 m")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  list(GET parts 1 file)
  list(GET parts 2 regex)
  planing_add_cli_test(cli.compare.bad.${what} TOOL planing-compare OUT ${bad_out}/compare_${what} CODE 2
    ARGS --vessel ${m233} --full-scale-length-m 15.1 --trial-summary ${gen}/${file} --output ${bad_out}/compare_${what}
    STDERR_REGEX "${regex}" ABSENT_FILES ${bad_out}/compare_${what})
endforeach()
set_tests_properties(cli.simulate.turning_from_file PROPERTIES FIXTURES_SETUP kvlcc2_turning_track)
planing_add_cli_test(cli.compare.turning_track_as_zigzag TOOL planing-compare OUT ${bad_out}/compare_turn_as_zigzag CODE 2
  REQUIRES kvlcc2_turning_track
  ARGS --vessel ${kvlcc2} --full-scale-length-m 320 --trial-track ${sim_out}/turning/turning_circle.csv --manoeuvre zigzag
       --output ${bad_out}/compare_turn_as_zigzag
  STDERR_REGEX "turning_circle\\.csv: expected a zig-zag .*got a track whose rudder stays on one side; a turning circle is compared with --manoeuvre turning"
  ABSENT_FILES ${bad_out}/compare_turn_as_zigzag)

# --quiet means no progress on stderr, in every tool.
planing_add_cli_test(cli.quiet.simulate TOOL planing-simulate OUT ${bad_out}/quiet_sim CODE 0
  ARGS --quiet --vessel ${kvlcc2} --manoeuvre stability --output ${bad_out}/quiet_sim STDERR_REGEX "^$")
planing_add_cli_test(cli.quiet.compare TOOL planing-compare OUT ${bad_out}/quiet_compare CODE 0
  ARGS --quiet --vessel ${m233} --full-scale-length-m 15.1 --trial-summary ${voyager} --output ${bad_out}/quiet_compare
  STDERR_REGEX "^$")
planing_add_cli_test(cli.quiet.fit TOOL planing-fit OUT ${bad_out}/quiet_fit CODE 0 REQUIRES linear_campaign
  ARGS --quiet --campaign ${tank_out}/campaign --model ${CMAKE_CURRENT_SOURCE_DIR}/data/tank/linear_model.yaml
       --output ${bad_out}/quiet_fit STDERR_REGEX "^$")

# Sweeps keep their finished values; a failed value names itself, what diverged and why.
planing_add_cli_test(cli.simulate.sweep_third_value_diverges TOOL planing-simulate OUT ${bad_out}/sweep_nr CODE 3
  ARGS --vessel ${m233} --rudder-deg 20 --sweep hull.Nr.scale=1,2,-1e6 --output ${bad_out}/sweep_nr
  STDERR_REGEX "sweep value failed: hull\\.Nr\\.scale = -1e\\+06: turning_circle: simulation diverged at t = [^:]+ (before|after) the execute: the yaw rate r reached .*check the yaw damping \\(Nr\\).*1 of 3 sweep values failed"
  STDERR_NOT_REGEX "speed ran away"
  EXPECT_FILES ${bad_out}/sweep_nr/metrics.json
  CONTENT_FILE ${bad_out}/sweep_nr/sweep.csv CONTENT_REGEX "^hull\\.Nr\\.scale,status,[^\n]*\n1,ok,[^\n]*\n2,ok,[^\n]*\n-1000000,failed,nan")
planing_add_cli_test(cli.simulate.sweep_stiff_roll_damping TOOL planing-simulate OUT ${bad_out}/sweep_kappa CODE 3
  ARGS --vessel ${m233} --rudder-deg 20 --sweep damping.kappa_roll=0.4,1e12 --output ${bad_out}/sweep_kappa
  STDERR_REGEX "sweep value failed: damping\\.kappa_roll = 1e\\+12: turning_circle: simulation failed .*step size .*stiff"
  STDERR_NOT_REGEX "speed ran away"
  CONTENT_FILE ${bad_out}/sweep_kappa/sweep.csv CONTENT_REGEX "\n0\\.4,ok,[^\n]*\n1e\\+12,failed")

# A run that fails after its output was started leaves the previous output as it was and
# says so: a KVLCC2 whose yaw damping Nr is made a million times its size with the wrong
# sign diverges in the turn.
file(READ ${PROJECT_SOURCE_DIR}/vessels/kvlcc2_mmg.yaml kvlcc2_bundled)
string(REPLACE "    Nr: -0.049" "    Nr: 49000.0" text "${kvlcc2_bundled}")
file(WRITE ${gen}/kvlcc2_diverging_yaw.yaml "${text}")
planing_add_cli_test(cli.output.previous_output_for_a_failed_run TOOL planing-simulate OUT ${bad_out}/previous CODE 0
  SETUP previous_simulate_output
  ARGS --quiet --vessel ${kvlcc2} --manoeuvre stability --output ${bad_out}/previous)
planing_add_cli_test(cli.output.a_failed_run_leaves_the_previous_output TOOL planing-simulate OUT ${bad_out}/none CODE 3
  REQUIRES previous_simulate_output
  ARGS --vessel ${gen}/kvlcc2_diverging_yaw.yaml --manoeuvre turning --output ${bad_out}/previous --overwrite
  STDERR_REGEX "numerical failure: turning_circle: simulation diverged .*the yaw rate r reached.*\nplaning-simulate: nothing was written: '[^']*previous' is as it was"
  ABSENT_FILES ${bad_out}/previous/turning_circle.csv
  CONTENT_FILE ${bad_out}/previous/metrics.json CONTENT_REGEX "\"manoeuvre\": \"stability\"")

# The Python module's tests (pytest, tests/python, label python): every planingkit call
# against its tool on the same input, the typed exceptions, the example and the install. One
# ctest test per file, so that they run in parallel; each pytest session in its own folder.
if(PLANING_BUILD_PYTHON)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/python/pytest)
  file(GLOB planing_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS planing_python_tests)
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_BINARY_DIR}/python/pytest/${stem} ${file})
    set_tests_properties(python.${stem} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_BINARY_DIR}/python/mplconfig;PLANING_SOURCE_DIR=${PROJECT_SOURCE_DIR};PLANING_TOOLS_DIR=${CMAKE_BINARY_DIR}/tools;PLANING_BUILD_DIR=${CMAKE_BINARY_DIR};PLANING_REFDATA_DIR=${PLANING_REFDATA_DIR};PLANING_CMAKE_COMMAND=${CMAKE_COMMAND}")
  endforeach()
endif()
