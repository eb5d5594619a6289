# SPDX-License-Identifier: MIT
# The command line end to end: `ovaldem` run on the tiny case and on bad
# input, its outputs checked by these scripts; studies here and on a real
# one-node Slurm cluster.
# The command line end to end: a tiny case runs and writes its outputs; a
# misspelt key fails with a one-line message naming it. Each test checks the
# exit status and the output (tests/cli/expect.sh); the tests of the
# tiny case's outputs require its fixture, which starts from an empty folder.
set(EXPECT bash ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(TINY ${OVALDEM_TESTS_OUT}/tiny-shear)

# A test script run on the tiny case: SCRIPT OVALDEM CASE.toml WORKDIR. The
# scripts exit non-zero on the first failed check.
function(ovaldem_case_script name script workdir)
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:ovaldem>
                   ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/${workdir})
endfunction()
add_test(NAME cli.run_tiny_case
         COMMAND ${EXPECT} --fresh ${TINY} 0 "peak mobilised friction angle [0-9.]+ deg.*wrote .*summary.json"
                 $<TARGET_FILE:ovaldem> run ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml --out ${TINY})
set_tests_properties(cli.run_tiny_case PROPERTIES FIXTURES_SETUP tiny_shear)
add_test(NAME cli.summary_of_tiny_case
         COMMAND ${EXPECT} 0 "\"packing_fraction\": 0[.][0-9]+.*\"peak_friction_deg\": [0-9.]+"
                 ${CMAKE_COMMAND} -E cat ${TINY}/summary.json)
set_tests_properties(cli.summary_of_tiny_case PROPERTIES FIXTURES_REQUIRED tiny_shear)

# Every saved state loads (checksums included): exported, all three.
add_test(NAME cli.states_of_tiny_case
         COMMAND ${EXPECT} --fresh ${TINY}-states-csv 0 "wrote 3 states as csv"
                 $<TARGET_FILE:ovaldem> export ${TINY}/states --format csv -o ${TINY}-states-csv)
set_tests_properties(cli.states_of_tiny_case PROPERTIES FIXTURES_REQUIRED tiny_shear)

# --threads changes nothing: the same case on 1 and on 3 threads writes
# byte-identical states and series.
add_test(NAME cli.tiny_case_on_three_threads
         COMMAND ${EXPECT} --fresh ${TINY}-3 0 "wrote .*summary.json"
                 $<TARGET_FILE:ovaldem> run ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml --threads 3 --out ${TINY}-3)
set_tests_properties(cli.tiny_case_on_three_threads PROPERTIES FIXTURES_SETUP tiny_shear_3)
add_test(NAME cli.threads_give_identical_states
         COMMAND ${CMAKE_COMMAND} -E compare_files ${TINY}/final.state ${TINY}-3/final.state)
set_tests_properties(cli.threads_give_identical_states PROPERTIES FIXTURES_REQUIRED "tiny_shear;tiny_shear_3")
add_test(NAME cli.threads_give_identical_series
         COMMAND ${CMAKE_COMMAND} -E compare_files ${TINY}/series.csv ${TINY}-3/series.csv)
set_tests_properties(cli.threads_give_identical_series PROPERTIES FIXTURES_REQUIRED "tiny_shear;tiny_shear_3")

# Runs that survive being killed: SIGKILL or SIGTERM mid-shear, then
# --resume, gives the uninterrupted run's files byte for byte.
ovaldem_case_script(cli.resume_after_kill resume.sh resume)
set_tests_properties(cli.resume_after_kill PROPERTIES TIMEOUT 300)
# Shear to gamma 250% (the top plate three cell widths on) stays sound, and
# the run split over three invocations is the uninterrupted one byte for byte.
ovaldem_case_script(cli.long_shear_split_in_three long_shear.sh long-shear)
set_tests_properties(cli.long_shear_split_in_three PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "all checks passed")

# No default deletes a run: a second run, a shear and a live view into a
# folder that holds one refuse and leave every byte; --overwrite replaces it;
# a done study point is left; the default threads under taskset -c 0.
ovaldem_case_script(cli.no_silent_loss no_silent_loss.sh no-silent-loss)
set_tests_properties(cli.no_silent_loss PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "all checks passed")

# Every relative link and anchor of the README and docs/*.md resolves.
add_test(NAME cli.doc_links COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.doc_links PROPERTIES PASS_REGULAR_EXPRESSION "all checks passed")

# The demo as a golden run: the built-in case's series, final state and
# summary against tests/data/golden-demo.json (about a minute).
add_test(NAME cli.golden_demo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_demo.sh $<TARGET_FILE:ovaldem>
                 ${PROJECT_SOURCE_DIR}/apps/cases/monotonic-oval.toml ${OVALDEM_TESTS_OUT}/golden-demo
                 ${OVALDEM_TESTS_DIR}/data/golden-demo.json)
set_tests_properties(cli.golden_demo PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "all checks passed"
                     FIXTURES_SETUP golden_demo)

# Outputs under a file-size limit (as on a full disk) and unwritable outputs.
ovaldem_case_script(cli.outputs_under_a_full_disk disk_full.sh disk-full)
set_tests_properties(cli.outputs_under_a_full_disk PROPERTIES TIMEOUT 300)

# Exports read back by VTK's own reader (python3-vtk9) and by LAMMPS's
# read_dump; bad arguments refused.
ovaldem_case_script(cli.exports_read_by_vtk_and_lammps exports.sh exports)
set_tests_properties(cli.exports_read_by_vtk_and_lammps PROPERTIES TIMEOUT 300)

# The dump's ellipses as OVITO's automatic column mapping and LAMMPS's
# read_data (atom_style ellipsoid) take them.
ovaldem_case_script(cli.dump_ellipses_for_ovito_and_lammps dump_ellipses.sh dump-ellipses)

# Studies: the local executor, bad study files, and a real one-node Slurm
# cluster (started and stopped by the test; needs root, slurm-wlm, munge).
ovaldem_case_script(sweep.local_executor sweep_local.sh sweep-local)
set_tests_properties(sweep.local_executor PROPERTIES TIMEOUT 300)
ovaldem_case_script(sweep.bad_study_files bad_studies.sh bad-studies)
add_test(NAME sweep.slurm_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:ovaldem>
                 ${OVALDEM_TESTS_DIR}/studies/tiny.toml ${OVALDEM_TESTS_OUT}/sweep-slurm)

# Alone: its tasks and the cluster's daemons want the machine's cores.
set_tests_properties(sweep.slurm_cluster PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# --version and summary.json name the commit; progress on stderr; usage
# errors exit 2; the man page and the bash completion hold every command.
add_test(NAME cli.conventions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/conventions.sh $<TARGET_FILE:ovaldem>
                 ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/conventions
                 ${CMAKE_BINARY_DIR}/ovaldem.1 ${PROJECT_SOURCE_DIR})
add_test(NAME cli.misspelt_key_is_named
         COMMAND ${EXPECT} 1 "^ovaldem: error: [^ ]*bad-key.toml:18: material.eta_tt: unknown key [(]misspelt[?][)]$"
                 $<TARGET_FILE:ovaldem> run ${OVALDEM_TESTS_DIR}/cases/bad-key.toml)
add_test(NAME cli.movie_from_saved_states
         COMMAND ${EXPECT} 0 "wrote .*remade.mp4 \\(3 frames from"
                 $<TARGET_FILE:ovaldem> movie ${TINY}/states -o ${TINY}/remade.mp4 --width 400)
set_tests_properties(cli.movie_from_saved_states PROPERTIES FIXTURES_REQUIRED tiny_shear)
add_test(NAME cli.render_final_state
         COMMAND ${EXPECT} 0 "wrote .*final.png \\(600 x [0-9]+ px"
                 $<TARGET_FILE:ovaldem> render ${TINY}/final.state -o ${TINY}/final.png --arrows --width 600)
set_tests_properties(cli.render_final_state PROPERTIES FIXTURES_REQUIRED tiny_shear)

# The incremental u_x over the last 0.5% (the state before), and a state
# with no earlier one beside it to start a window from.
add_test(NAME cli.render_dux
         COMMAND ${EXPECT} 0 "wrote .*dux.png \\(600 x [0-9]+ px, dux in \\[0, 1\\]\\)"
                 $<TARGET_FILE:ovaldem> render ${TINY}/states/state_00002.bin -o ${TINY}/dux.png --color-by dux
                 --window 0.005 --width 600)
add_test(NAME cli.render_dux_without_an_earlier_state
         COMMAND ${EXPECT} 1 "error: .*state_00000.bin: no earlier sheared state beside it to start a strain window from"
                 $<TARGET_FILE:ovaldem> render ${TINY}/states/state_00000.bin -o ${TINY}/dux0.png --color-by dux)
set_tests_properties(cli.render_dux cli.render_dux_without_an_earlier_state PROPERTIES FIXTURES_REQUIRED tiny_shear)
add_test(NAME cli.band_of_corrupt_png
         COMMAND ${EXPECT} 1 "error: .*corrupt.png: corrupt PNG"
                 sh -c "printf '\\211PNG\\r\\n\\032\\n garbage' > ${OVALDEM_TESTS_OUT}/corrupt.png && exec $<TARGET_FILE:ovaldem> band ${OVALDEM_TESTS_OUT}/corrupt.png")
add_test(NAME cli.plot_tiny_case
         COMMAND ${EXPECT} 0 "wrote .*path.png \\(1200 x 900 px, 1 series\\)"
                 $<TARGET_FILE:ovaldem> plot ${TINY}/series.csv --kind stress-path -o ${TINY}/path.png)
set_tests_properties(cli.plot_tiny_case PROPERTIES FIXTURES_REQUIRED tiny_shear)

# The band over a movie's frames, from the movie's own calibration.
add_test(NAME cli.band_of_a_movie
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/band_movie.sh $<TARGET_FILE:ovaldem> ${TINY}/states
                 ${OVALDEM_TESTS_OUT}/band-movie)
set_tests_properties(cli.band_of_a_movie PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 120)
# One movie command, the same bytes every time.
ovaldem_case_script(cli.movie_is_reproducible movie_reproducible.sh movie-reproducible)
add_test(NAME cli.band_of_tiny_case
         COMMAND ${EXPECT} 0 "fwhm +[0-9.]+ mm = +[0-9.]+ d.*wrote .*band.png"
                 $<TARGET_FILE:ovaldem> band ${TINY}/final.state --plot ${TINY}/band.png)
set_tests_properties(cli.band_of_tiny_case PROPERTIES FIXTURES_REQUIRED tiny_shear)

# `ovaldem paper --quick --seeds 2` end to end (about half a minute), then its outputs checked.
add_test(NAME cli.paper_quick
         COMMAND ${EXPECT} --fresh ${OVALDEM_TESTS_OUT}/paper-quick 0 "ovaldem paper: 6 cases .quick., 2 seeds"
                 $<TARGET_FILE:ovaldem> paper --quick --seeds 2 --out ${OVALDEM_TESTS_OUT}/paper-quick)
set_tests_properties(cli.paper_quick PROPERTIES TIMEOUT 600 FIXTURES_SETUP paper_quick)
# A second paper into the same folder is refused before any work (its runs kept).
add_test(NAME cli.paper_refuses_to_replace_a_paper
         COMMAND ${EXPECT} 1 "paper-quick/[a-z-]+ holds a complete run .summary.json.: --overwrite replaces the paper's runs"
                 $<TARGET_FILE:ovaldem> paper --quick --out ${OVALDEM_TESTS_OUT}/paper-quick)
set_tests_properties(cli.paper_refuses_to_replace_a_paper PROPERTIES FIXTURES_REQUIRED paper_quick)
add_test(NAME cli.view_names_the_bad_key
         COMMAND sh -c "$<TARGET_FILE:ovaldem> view ${OVALDEM_TESTS_DIR}/cases/bad-key.toml --port 0 2>&1; echo status $?")
set_tests_properties(cli.view_names_the_bad_key PROPERTIES
  PASS_REGULAR_EXPRESSION "error: .*bad-key.toml:[0-9]+: material.eta_tt: unknown key.*status 1")

# 150 clients trickling a byte a second starve no one: page, status and
# frames each answered within 1 s; no trickler kept past the header
# deadline; the per-address limit off loopback.
add_test(NAME cli.view_slow_clients
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_slow_clients.py $<TARGET_FILE:ovaldem>
                 ${OVALDEM_TESTS_OUT}/tiny-shear/states ${OVALDEM_TESTS_OUT}/view-slow-clients)
set_tests_properties(cli.view_slow_clients PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 180
                     PASS_REGULAR_EXPRESSION "slow clients: all checks passed")

# Beyond loopback a token: generated and printed once, or given and never printed.
add_test(NAME cli.view_token
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_token.sh $<TARGET_FILE:ovaldem>
                 ${OVALDEM_TESTS_OUT}/tiny-shear/states ${OVALDEM_TESTS_OUT}/view-token)
set_tests_properties(cli.view_token PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "view token checks passed")

# The solver's SIMD kernels still vectorise (kernels_vectorise.sh): their
# AVX2 and AVX-512 clones exist only in GCC builds for x86-64, and only an
# optimised build without sanitizers is held to it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND NOT OVALDEM_SANITIZE AND CMAKE_BUILD_TYPE MATCHES "Release|RelWithDebInfo")
  add_test(NAME cli.kernels_vectorise
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernels_vectorise.sh $<TARGET_FILE:ovaldem_solver>
                   ${PROJECT_SOURCE_DIR}/solver)
endif()

# Every `ovaldem ...` command line of the README and docs/*.md parses with
# the real option tables (ovaldem --parse-only runs nothing).
add_test(NAME cli.doc_commands COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands.py $<TARGET_FILE:ovaldem>
                                       ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.doc_commands PROPERTIES PASS_REGULAR_EXPRESSION "all checks passed")

# The numbers the docs quote are the files commands wrote: each generated
# block of README.md and docs/*.md equals what tests/cli/doc_tables.py
# makes of its file (media/paper/summary.md, tests/data/golden-demo.json).
add_test(NAME cli.doc_tables COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_tables.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.doc_tables PROPERTIES PASS_REGULAR_EXPRESSION "all checks passed")
