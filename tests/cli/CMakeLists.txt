# End-to-end checks of the `flapsim` executable: exit codes and messages (see run_cli_test.sh).
set(CLI_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh)
set(CASES ${PROJECT_SOURCE_DIR}/cases/wing)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)

# flapsim_cli_test(NAME STATUS STDERR_REGEX [--stdout RE] [--pre SH] [--check SH] -- CMD...):
# test cli.NAME, run in a fresh temporary directory (@TMP@ in arguments and shell code).
# The arguments are a CMake list: shell code must not contain ';' (use && instead).
set(FLAPSIM $<TARGET_FILE:flapsim_cli>)
set(SHIPPED ${CASES}/mav1_passive_p4.yaml)
function(flapsim_cli_test name status regex)
  add_test(NAME cli.${name} COMMAND bash ${CLI_SCRIPT} ${status} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

# --- usage ------------------------------------------------------------------------------------
flapsim_cli_test(help_lists_wing_sweep_and_plot 0 [[^$]]
  --stdout [[^ +wing +]] --stdout [[^ +sweep +]] --stdout [[^ +plot +]]
  -- ${FLAPSIM} --help)
flapsim_cli_test(version_prints_a_version 0 [[^$]] --stdout [[^[0-9]+\.[0-9]+\.[0-9]+]]
  -- ${FLAPSIM} --version)
# The CFD tier's subcommands run in flapsim-cfd (apps/flapsim/cli_app.hpp): listed by --help, their
# own --help from flapsim-cfd, and a clear error where flapsim-cfd is not beside flapsim.
flapsim_cli_test(help_lists_the_cfd_tier 0 [[^$]]
  --stdout [[^ +mesh +Mesh files]] --stdout [[^ +cfd +]] --stdout [[^ +fsi +]] --stdout [[^ +calibrate +]]
  -- ${FLAPSIM} --help)
flapsim_cli_test(cfd_help_comes_from_the_cfd_tier 0 [[^$]] --stdout [[CASE TEXT REQUIRED +Flow case file]]
  -- ${FLAPSIM} cfd --help)
flapsim_cli_test(cfd_tier_runs_through_flapsim 0 [[^$]] --stdout [[block 'fluent_2d_quads': 2D, 9 points, 4 cells]]
  -- ${FLAPSIM} mesh info ${PROJECT_SOURCE_DIR}/tests/data/mesh/fluent_2d_quads.msh)
flapsim_cli_test(cfd_tier_missing_is_named 1 [[^flapsim: error: 'mesh' needs the CFD tier's executable .*/flapsim-cfd: No such file]]
  --pre "cp ${FLAPSIM} @TMP@/flapsim"
  -- @TMP@/flapsim mesh info ${PROJECT_SOURCE_DIR}/tests/data/mesh/fluent_2d_quads.msh)
flapsim_cli_test(no_subcommand_fails nonzero [[subcommand]] -- ${FLAPSIM})
flapsim_cli_test(unknown_subcommand_fails nonzero [[subcommand|frob]] -- ${FLAPSIM} frob)
flapsim_cli_test(unknown_subcommand_is_named nonzero [[frob]] -- ${FLAPSIM} frob)
flapsim_cli_test(wing_without_case_fails nonzero [[CASE is required]] -- ${FLAPSIM} wing)
flapsim_cli_test(wing_missing_case_file 1
  [[^flapsim: error: .*/does_not_exist\.yaml: cannot open case file]]
  --check [[test ! -e @TMP@/out]]
  -- ${FLAPSIM} wing ${BAD}/does_not_exist.yaml --out @TMP@/out)
flapsim_cli_test(wing_set_without_equals 1 [[^flapsim: error: --set hinge\.stiffness: expected key=value]]
  -- ${FLAPSIM} wing ${SHIPPED} --set hinge.stiffness --out @TMP@/out)
flapsim_cli_test(wing_set_bad_value_names_the_set 1
  [[^flapsim: error: --set wing\.planform\.span=-1mm: wing\.planform\.span: non-physical]]
  --check [[test ! -e @TMP@/out]]
  -- ${FLAPSIM} wing ${SHIPPED} --set wing.planform.span=-1mm --out @TMP@/out)
flapsim_cli_test(sweep_vary_without_equals 1 [[^flapsim: error: --vary hinge\.stiffness: expected key=v1,v2]]
  -- ${FLAPSIM} sweep ${SHIPPED} --vary hinge.stiffness --out @TMP@/out)
flapsim_cli_test(plot_takes_no_set 1 [[flapsim plot takes no --set]]
  -- ${FLAPSIM} plot @TMP@ --set a=b)

# --- bad case files: exit 1, "error: FILE:LINE: KEY: reason", nothing written --------------
function(flapsim_bad_case name regex)
  flapsim_cli_test(bad_${name} 1 "^flapsim: error: .*/${name}\\.yaml:${regex}"
    --check [[test ! -e @TMP@/out]]
    -- ${FLAPSIM} wing ${BAD}/${name}.yaml --out @TMP@/out)
endfunction()
flapsim_bad_case(malformed_yaml [[8:18: malformed YAML]])
flapsim_bad_case(unknown_top_key [[3: unknown key 'colour']])
flapsim_bad_case(unknown_nested_key [[10: unknown key 'wing\.planform\.spam' in section wing\.planform]])
flapsim_bad_case(missing_stiffness [[18: hinge\.stiffness: required value]])
flapsim_bad_case(missing_span [[7: wing\.planform\.span: required value]])
flapsim_bad_case(negative_span [[8: wing\.planform\.span: non-physical value]])
flapsim_bad_case(zero_jy [[14: wing\.inertia\.Jy: ]])
flapsim_bad_case(negative_stiffness [[18: hinge\.stiffness: non-physical value]])
flapsim_bad_case(negative_density [[5: fluid\.density: non-physical value]])
flapsim_bad_case(zero_frequency [[26: kinematics\.flap\.frequency: ]])
flapsim_bad_case(dt_longer_than_run [[29: time\.dt: time step is longer than the run]])
flapsim_bad_case(wrong_dimension [[8: wing\.planform\.span: '15 mg' cannot be converted to m \(wrong dimension\)]])
flapsim_bad_case(unknown_preset [[21: aero\.preset: unknown QS preset 'P9' \(known: P1, ]])
flapsim_bad_case(unknown_integrator [[30: time\.integrator: 'euler' is not one of: rk4, modified-euler, dopri5]])
flapsim_bad_case(output_dt_not_multiple [[31: time\.output_dt: must be a whole multiple of dt]])
flapsim_bad_case(geometric_dopri5 [[33: time\.integrator: the geometric limiter]])
flapsim_bad_case(inertia_triangle [[15: wing\.inertia\.Jz: non-physical inertia]])
flapsim_bad_case(missing_table [[8: wing\.planform\.file: .*no_such_planform\.csv: cannot open]])
flapsim_bad_case(bad_table_row [[8: wing\.planform\.file: .*bad_planform\.csv:4: expected three numbers, got '10,abc,1\.0']])

# --- runs -------------------------------------------------------------------------------------
# 3 cycles at 100 Hz, dt = 0.01 ms: 3000 steps + the initial state + the header = 3002 lines.
flapsim_cli_test(wing_quiet_run_writes_run_directory_and_nothing_on_stderr 0 [[^$]]
  --check [[test -s @TMP@/out/timeseries.csv && test -s @TMP@/out/summary.json && test -s @TMP@/out/case.yaml]]
  --check [[grep -q '"status": "ok"' @TMP@/out/summary.json]]
  --check [[grep -q '"mean_lift\[N\]"' @TMP@/out/summary.json]]
  --check [[test "$(wc -l < @TMP@/out/timeseries.csv)" -eq 602]]
  --check [[head -n 1 @TMP@/out/timeseries.csv | grep -q '^t\[s\],phi\[rad\],theta\[rad\],']]
  --check "cmp ${SHIPPED} @TMP@/out/case.yaml"
  -- ${FLAPSIM} wing ${SHIPPED} --set time.cycles=3 --quiet --out @TMP@/out)
flapsim_cli_test(wing_run_reports_mean_lift_and_run_directory 0
  [[^flapsim: info: mav1-passive-p4: mean lift [0-9.]+ mN]]
  --check [[test -s @TMP@/out/summary.json]]
  -- ${FLAPSIM} wing ${SHIPPED} --set time.cycles=3 --out @TMP@/out)
flapsim_cli_test(wing_default_run_directory_is_runs_slash_name 0 [[^$]]
  --check [[grep -q '"status": "ok"' @TMP@/runs/mav1-passive-p4/summary.json]]
  -- ${FLAPSIM} wing ${SHIPPED} --set time.cycles=3 --quiet)
# The lagged added-mass form diverges in water (dissertation Sec. 2.3.6).
flapsim_cli_test(wing_diverging_run_exits_1_and_keeps_what_it_computed 1
  [[^flapsim: error: .*non-finite]]
  --check [[test "$(wc -l < @TMP@/out/timeseries.csv)" -ge 2]]
  --check [[grep -q '"status": "failed"' @TMP@/out/summary.json]]
  --check [[grep -q '"message": ".*non-finite' @TMP@/out/summary.json]]
  --check [[! grep -Eiq '(^|,)[-+]?(nan|inf)' @TMP@/out/timeseries.csv]]
  -- ${FLAPSIM} wing ${SHIPPED} --set time.cycles=3 --set aero.added_inertia=lagged
     --set fluid.medium=water --quiet --out @TMP@/out)
flapsim_cli_test(sweep_writes_csv_with_two_rows_and_markdown 0 [[^$]]
  --check [[test "$(wc -l < @TMP@/out/sweep.csv)" -eq 3]]
  --check [[head -n 1 @TMP@/out/sweep.csv | grep -q '^hinge\.stiffness\[N\*m/rad\],mean_lift\[N\]']]
  --check [[test "$(grep -c ',ok$' @TMP@/out/sweep.csv)" -eq 2]]
  --check [[awk -F, 'NR>1 { k[NR] = $1 } END { exit !(k[2] > 0.999e-6 && k[2] < 1.001e-6 && k[3] > 1.999e-6 && k[3] < 2.001e-6) }' @TMP@/out/sweep.csv]]
  --check [[test -s @TMP@/out/sweep.md && test "$(grep -c '^| [12]uN\*m/rad |' @TMP@/out/sweep.md)" -eq 2]]
  -- ${FLAPSIM} sweep ${SHIPPED} --vary hinge.stiffness=1uN*m/rad,2uN*m/rad
     --set time.cycles=3 --jobs 1 --quiet --out @TMP@/out)

# --- plot (python/flapsim_plot.py with /usr/bin/python3 and matplotlib) -----------------------
flapsim_cli_test(plot_run_directory_writes_pngs 0 [[^$]]
  --pre "${FLAPSIM} wing ${SHIPPED} --set time.cycles=3 --quiet --out @TMP@/run"
  --check [[test -s @TMP@/run/plots/angles.png && test -s @TMP@/run/plots/forces.png]]
  --check [[test -s @TMP@/run/plots/lift_components.png && test -s @TMP@/run/plots/moments.png]]
  --check [[test -s @TMP@/run/plots/power.png]]
  --check [[test "$(head -c 4 @TMP@/run/plots/angles.png | tail -c 3)" = PNG]]
  -- ${FLAPSIM} plot @TMP@/run --quiet)
flapsim_cli_test(plot_sweep_directory_writes_sweep_png 0 [[^$]]
  --pre "${FLAPSIM} sweep ${SHIPPED} --vary hinge.stiffness=1uN*m/rad,2uN*m/rad --set time.cycles=3 --jobs 1 --quiet --out @TMP@/sweep"
  --check [[test "$(head -c 4 @TMP@/pngs/sweep.png | tail -c 3)" = PNG]]
  -- ${FLAPSIM} plot @TMP@/sweep --out @TMP@/pngs --quiet)
flapsim_cli_test(plot_empty_directory_fails 1
  [[^flapsim plot: .*empty: none of timeseries\.csv, sweep\.csv, assembly\.csv, residuals\.csv, preset\.yaml, optimize\.csv found]]
  --pre [[mkdir @TMP@/empty]]
  --check [[test ! -e @TMP@/empty/plots]]
  -- ${FLAPSIM} plot @TMP@/empty)

# --- vehicle ------------------------------------------------------------------------------------
flapsim_cli_test(mav_run_writes_run_directory 0 [[^$]]
  --check [[test -s @TMP@/out/timeseries.csv && test -s @TMP@/out/summary.json && test -s @TMP@/out/case.yaml]]
  --check [[grep -q '"status": "ok"' @TMP@/out/summary.json]]
  --check [[head -n 1 @TMP@/out/timeseries.csv | grep -q '^t\[s\],x_b\[m\],y_b\[m\],z_b\[m\],roll_b\[rad\],pitch_b\[rad\],yaw_b\[rad\],phi_1\[rad\],theta_1\[rad\],phi_2\[rad\],theta_2\[rad\]']]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --set time.end=0.02s --quiet --out @TMP@/out)
# Issue 13 defect 1: without gravity the run reports the force in N (it once ended in an internal error).
flapsim_cli_test(mav_without_gravity_reports_the_vertical_force_in_newtons 0
  [[mean wing vertical force -?[0-9.e+-]+ N \(no weight: gravity 0\)]]
  --check [[grep -q '"status": "ok"' @TMP@/out/summary.json && grep -q 'mean_wing_vertical_force\[N\]' @TMP@/out/summary.json]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --set gravity=0 --set time.end=0.02s --out @TMP@/out)
# Issue 13 defect 4: the attitude by the output columns' names (the vector is [yaw, pitch, roll]).
flapsim_cli_test(mav_attitude_by_name_sets_the_pitch_column 0 [[^$]]
  --check [[awk -F, 'NR==1 && $6 != "pitch_b[rad]" {exit 1} NR==2 {exit !($6 > 0.17453 && $6 < 0.17454 && $5 == 0)}' @TMP@/out/timeseries.csv]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --set initial.pitch=10deg --set time.end=1ms --quiet --out @TMP@/out)
flapsim_cli_test(mav_attitude_given_twice_is_refused 1 [[initial\.pitch: give the attitude either as 'attitude' or as roll, pitch, yaw]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --set initial.pitch=10deg "--set=initial.attitude=[0, 0, 0]" --out @TMP@/out)
flapsim_cli_test(mav_diverging_run_keeps_rows_and_failed_summary 1 [[non-finite|diverg]]
  --check [[grep -q '"status": "failed"' @TMP@/out/summary.json]]
  --check [[test "$(wc -l < @TMP@/out/timeseries.csv)" -ge 2]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav2_underwater_test1.yaml --set aero.added_mass=lagged --set time.end=0.3s --quiet --out @TMP@/out)
flapsim_cli_test(mav_sweep_writes_table_and_plots 0 [[^$]]
  --check [[head -n 1 @TMP@/out/sweep.csv | grep -q '^vehicle\.wing\.hinge_stiffness\[N\*m/rad\],final_x_b\[m\]']]
  --check [[test "$(grep -c ',ok$' @TMP@/out/sweep.csv)" -eq 2]]
  --check [[grep -q '^| 1uN\*m/rad |' @TMP@/out/sweep.md]]
  --check "${FLAPSIM} plot @TMP@/out --quiet && test -s @TMP@/out/plots/sweep.png"
  -- ${FLAPSIM} sweep ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --vary vehicle.wing.hinge_stiffness=1uN*m/rad,2uN*m/rad --set time.end=0.01s --quiet --out @TMP@/out)
# Issue 13: the design study writes its log, one run per evaluation, the best point, and a plot.
flapsim_cli_test(optimize_study_writes_log_runs_best_and_plot 0 [[^$]]
  --check [[head -n 1 @TMP@/out/optimize.csv | grep -q '^evaluation\[1\],hinge\.stiffness\[N\*m/rad\],kinematics\.flap\.amplitude\[rad\],objective:mean_lift\[N\]/mean_power\[W\]']]
  --check [[grep -q '"status": "ok"' @TMP@/out/summary.json && grep -q '"set": "--set hinge.stiffness=' @TMP@/out/summary.json]]
  --check [[test -s @TMP@/out/evaluations/eval-0001/timeseries.csv]]
  --check "${FLAPSIM} plot @TMP@/out --quiet && test -s @TMP@/out/plots/optimize.png"
  -- ${FLAPSIM} optimize ${PROJECT_SOURCE_DIR}/cases/optimize/mav1_wing_lift_per_power.yaml --quiet --out @TMP@/out)
flapsim_cli_test(optimize_unknown_objective_names_the_summary_values 1 [=[not a summary value of this case \(there are: .*mean_lift\[N\]]=]
  -- ${FLAPSIM} optimize ${PROJECT_SOURCE_DIR}/cases/optimize/mav1_wing_lift_per_power.yaml --set objective.maximize=lyft --out @TMP@/out)
# Issue 13: a vehicle on a balance writes its clamp columns and means, and plots.
flapsim_cli_test(mav_clamped_run_writes_the_balance_reading 0 [[^$]]
  --check [[head -n 1 @TMP@/out/timeseries.csv | grep -q 'clamp_force_x0\[N\],clamp_force_y0\[N\],clamp_force_z0\[N\],clamp_moment_x_b\[N\*m\]']]
  --check [[grep -q '"mean_clamp_force_x0\[N\]"' @TMP@/out/summary.json]]
  --check "${FLAPSIM} plot @TMP@/out --quiet && test -s @TMP@/out/plots/clamp.png && test -s @TMP@/out/plots/flight.gif"
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_clamped_mixed_frequency.yaml --set time.cycles=1 --quiet --out @TMP@/out)
# A vehicle that cannot fly is refused before the run, naming the preset file's key.
flapsim_cli_test(mav_wing_root_inside_the_body_is_refused 1 [[vehicle\.wing: root at .* lies inside the body]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml "--set=vehicle.wing.root=[0 mm, 1 mm, 0 mm]" --out @TMP@/out)
flapsim_cli_test(mav_time_averaged_run_writes_one_row_per_period 0 [[^$]]
  --check [[test "$(wc -l < @TMP@/out/timeseries.csv)" -eq 6]]
  --check [[grep -q '"status": "ok"' @TMP@/out/summary.json]]
  -- ${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_time_averaged.yaml --set time.end=0.04s --quiet --out @TMP@/out)
flapsim_cli_test(mav_plot_writes_path_and_animation 0 [[^$]]
  --pre "${FLAPSIM} mav ${PROJECT_SOURCE_DIR}/cases/mav/mav1_open_loop.yaml --set time.end=0.02s --quiet --out @TMP@/run"
  --check [[test -s @TMP@/run/plots/path.png && test -s @TMP@/run/plots/flight.gif && test -s @TMP@/run/plots/body_attitude.png]]
  -- ${FLAPSIM} plot @TMP@/run --quiet)

# --- mesh (issue 4) ---------------------------------------------------------------------------
set(MESHES ${PROJECT_SOURCE_DIR}/tests/data/mesh)
set(CFD ${PROJECT_SOURCE_DIR}/cases/cfd)
flapsim_cli_test(mesh_info_reports_cells_and_patches 0 [[^$]]
  --stdout [[^block .*3D, .* cells]] --stdout [[^  +hexa +1]] --stdout [[^  +prism +1]]
  -- ${FLAPSIM} mesh info ${MESHES}/mixed_cells_v41.msh)
flapsim_cli_test(mesh_info_fluent 0 [[^$]] --stdout [[^block .*2D, .* 4 cells]]
  -- ${FLAPSIM} mesh info ${MESHES}/fluent_2d_quads.msh)
flapsim_cli_test(mesh_info_unknown_extension 1 [[^flapsim: error: .*\.yaml: unknown mesh file extension]]
  -- ${FLAPSIM} mesh info ${CFD}/overset_moving_cylinder.yaml)
flapsim_cli_test(mesh_info_truncated_file_names_it 1 [[^flapsim: error: .*cut\.vtk]]
  --pre "head -c 300 ${MESHES}/vtk_legacy_mixed.vtk > @TMP@/cut.vtk"
  -- ${FLAPSIM} mesh info @TMP@/cut.vtk)
flapsim_cli_test(mesh_convert_gmsh_to_vtu_and_back 0 [[wrote]]
  --check "${FLAPSIM} mesh info @TMP@/m.vtu | grep -q 'hexa  *1' && ${FLAPSIM} mesh convert @TMP@/m.vtu @TMP@/m.cgns -q && ${FLAPSIM} mesh info @TMP@/m.cgns | grep -q 'prism  *1'"
  -- ${FLAPSIM} mesh convert ${MESHES}/mixed_cells_v41.msh @TMP@/m.vtu)
flapsim_cli_test(mesh_convert_renumber_reports_bandwidth 0 [[half-bandwidth [0-9]+ -> [0-9]+]]
  -- ${FLAPSIM} mesh convert ${MESHES}/plot3d_two_blocks.xyz @TMP@/p.vtu --renumber)
flapsim_cli_test(mesh_assemble_moving_cylinder 0 [[0 orphans]]
  --check [[test -s @TMP@/run/background.pvd && test -s @TMP@/run/cylinder_00003.vtu && test $(wc -l < @TMP@/run/assembly.csv) -eq 5 && grep -q '"status": "ok"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_moving_cylinder.yaml --out @TMP@/run)
flapsim_cli_test(mesh_assemble_nested_layers 0 [[transition: [1-9][0-9]* hidden]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_nested_ellipse.yaml --out @TMP@/run --time 0 --time 0.3)
flapsim_cli_test(mesh_assemble_plate_wing_3d 0 [[0 orphans]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_plate_wing.yaml --out @TMP@/run --time 0.25)
flapsim_cli_test(mesh_assemble_orphans_fail_and_keep_results 1
  [[^flapsim: error: assembly at t = 0 s: [0-9]+ orphan cell\(s\).*block 'background']]
  --check [[test -s @TMP@/run/background_00000.vtu && grep -q '"status": "failed"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_moving_cylinder.yaml --out @TMP@/run --time 0
     --set blocks.cylinder.generate.radius=0.23 --set blocks.cylinder.transition_width=0.001)
flapsim_cli_test(mesh_assemble_leaving_the_background_fails 1
  [[^flapsim: error: assembly at t = 0 s: hole cutting: block 'cylinder' reaches outside block 'background']]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_moving_cylinder.yaml --out @TMP@/run --time 0
     --set "blocks.cylinder.generate.centre=[0.7, 0]")
flapsim_cli_test(mesh_assemble_unknown_key_is_named 1 [[unknown key 'blocks\.cylinder\.transition_widht'.*known here: .*transition_width]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_moving_cylinder.yaml --out @TMP@/run
     --set blocks.cylinder.transition_widht=0.01)
flapsim_cli_test(mesh_assemble_bad_parent_is_named 1 [[blocks\.cylinder\.parent.*'nowhere' is not a block]]
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_moving_cylinder.yaml --out @TMP@/run --set blocks.cylinder.parent=nowhere)
flapsim_cli_test(plot_overset_run_draws_every_block 0 [[^$]] --stdout [[assembly_00001\.png]]
  --pre "${FLAPSIM} mesh assemble ${CFD}/overset_nested_ellipse.yaml --out @TMP@/run --time 0 --time 0.5 -q"
  --check "test -s @TMP@/run/plots/assembly_counts.png && test -s @TMP@/run/plots/assembly_00000.png"
  -- ${FLAPSIM} plot @TMP@/run)
flapsim_cli_test(mesh_assemble_bending_wing 0 [[0 orphans]]
  --check "test $(wc -l < @TMP@/run/assembly.csv) -eq 4"
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_nested_ellipse.yaml --out @TMP@/run --time 0 --time 0.25 --time 0.5
     "--set=blocks.wing.deformation={type: bend, amplitude: 4 mm, length: 0.05 m, root: [0, 0], span_axis: [1, 0], direction: [0, 1], frequency: 1 Hz}")
flapsim_cli_test(mesh_assemble_inverting_deformation_fails 1 [[^flapsim: error: assembly at t = 0\.25 s: .*degenerate or inverted]]
  --check "test $(wc -l < @TMP@/run/assembly.csv) -eq 2"
  -- ${FLAPSIM} mesh assemble ${CFD}/overset_nested_ellipse.yaml --out @TMP@/run --time 0 --time 0.25
     "--set=blocks.wing.deformation={type: bend, amplitude: 0.05 m, length: 0.01 m, root: [0.05, 0], span_axis: [1, 0], direction: [1, 0], frequency: 1 Hz}")

# --- flapsim cfd (issue 5) ----------------------------------------------------------------------
flapsim_cli_test(cfd_steady_cavity_writes_the_run_directory 0 [[converged in]]
  --check [[test -s @TMP@/run/cavity.pvd && test $(grep -c 'timestep="0"' @TMP@/run/cavity.pvd) -eq 1 && test -s @TMP@/run/fields/cavity_000000.vtu && head -1 @TMP@/run/residuals.csv | grep -q 'continuity\[1\]' && grep -q '"status": "ok"' @TMP@/run/summary.json && grep -q '"converged": true' @TMP@/run/summary.json]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run "--set=blocks.cavity.generate.cells=[16, 16]")
flapsim_cli_test(cfd_moving_overset_cylinder_reports_the_assembly_share 0 [[grid motion and overset assembly: [0-9.]+ % of the run time]]
  --check [[test -s @TMP@/run/background.pvd && test -s @TMP@/run/cylinder.pvd && test $(wc -l < @TMP@/run/residuals.csv) -eq 4 && test $(wc -l < @TMP@/run/forces.csv) -eq 5 && head -1 @TMP@/run/forces.csv | grep -q 'cylinder/wall_cd\[1\]' && grep -q motion_assembly_fraction @TMP@/run/summary.json]]
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run --set time.end=3
     "--set=blocks.background.generate.cells=[64, 32]" --set blocks.cylinder.generate.n_around=48
     --set blocks.cylinder.generate.n_radial=10 --set blocks.cylinder.transition_width=0.04)
flapsim_cli_test(cfd_unknown_solver_key_is_named 1 [[unknown key 'solver\.relaxtion'.*known here: .*relaxation]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run --set solver.relaxtion=0.5)
flapsim_cli_test(cfd_missing_boundary_condition_is_named 1 [[patch 'top' of block 'cavity' has no boundary condition]]
  -- ${FLAPSIM} cfd ${BAD}/cfd_missing_condition.yaml --out @TMP@/run)
flapsim_cli_test(cfd_condition_for_an_unknown_patch_is_named 1 [[block 'cavity' has no patch 'lid' \(patches: .*top]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run "--set=blocks.cavity.boundaries.lid={type: wall}")
flapsim_cli_test(cfd_overset_boundary_takes_no_condition 1 [['outer' is the overset boundary of block 'cylinder']]
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run "--set=blocks.cylinder.boundaries.outer={type: wall}")
flapsim_cli_test(cfd_bad_inlet_expression_is_named 1 [[boundaries\.inlet\.velocity\.x: cannot parse expression]]
  -- ${FLAPSIM} cfd ${CFD}/channel_distorted.yaml --out @TMP@/run
     "--set=blocks.channel.boundaries.inlet={type: velocity-inlet, velocity: {x: '0.01*(1-exp(-t', y: '0'}}")
flapsim_cli_test(cfd_diverging_run_stops_and_keeps_its_results 1 [[^flapsim: error: flow solver: the fields became non-finite]]
  --check [[grep -q '"status": "failed"' @TMP@/run/summary.json && test $(ls @TMP@/run/fields | wc -l) -eq 2 && test $(wc -l < @TMP@/run/residuals.csv) -gt 2]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re1000.yaml --out @TMP@/run "--set=blocks.cavity.generate.cells=[16, 16]"
     --set solver.relaxation.velocity=1 --set solver.relaxation.pressure=1 --set solver.convection=central
     --set fluid.kinematic_viscosity=1e-5)
# A blow-up that stays finite (1e120 fields without a NaN: fringe cells feeding each other on an
# overlap thinner than the background cells) stops the run all the same, keeping what it computed
# (the step it is caught in depends on the linear solvers' path: 20 with BoomerAMG, 32 with the
# multigrid).
flapsim_cli_test(cfd_blow_up_with_finite_fields_stops_naming_the_step 1
  [[^flapsim: error: flow solver: the run diverged in step [0-9]+ \(t = .*cell volumes per time step]]
  --check [[grep -q '"status": "failed"' @TMP@/run/summary.json && test $(wc -l < @TMP@/run/residuals.csv) -gt 15]]
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run -q "--set=blocks.background.generate.cells=[48, 24]"
     --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8
     --set blocks.cylinder.generate.growth=1.2 --set time.step=0.25s --set time.end=10s)
flapsim_cli_test(cfd_immersed_cylinder_reports_the_force_on_the_solid 0 [[converged in]]
  --check [[grep -q '"immersed_faces"' @TMP@/run/summary.json && head -1 @TMP@/run/forces.csv | grep -q 'cylinder/outer_total_fx' && grep -q '"cylinder/outer": "immersed solid"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_immersed_cylinder.yaml --out @TMP@/run "--set=blocks.background.generate.cells=[30, 30]"
     --set blocks.cylinder.generate.n_around=32)
flapsim_cli_test(cfd_immersed_block_takes_no_condition 1 [[blocks\.cylinder\.boundaries.*immersed \(a solid region\): it takes no boundary conditions]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_immersed_cylinder.yaml --out @TMP@/run "--set=blocks.cylinder.boundaries={outer: {type: wall}}")
flapsim_cli_test(cfd_immersed_block_has_no_transition_width 1 [[blocks\.cylinder\.transition_width.*immersed.*does not apply]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_immersed_cylinder.yaml --out @TMP@/run --set blocks.cylinder.transition_width=0.01)
# Restart files (checkpoint: {every: N}, --restart DIR): restart_test.sh runs the moving overset
# cylinder coarse and compares the restarted run with the uninterrupted one, bit for bit.
set(RESTART_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.sh)
flapsim_cli_test(cfd_restart_equals_the_uninterrupted_run 0 [[^$]]
  -- bash ${RESTART_SCRIPT} equal ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@)
flapsim_cli_test(cfd_sigkill_at_a_random_moment_loses_at_most_one_checkpoint_interval 0 [[^$]]
  --stdout [[^killed after [0-9]+ steps]]
  -- bash ${RESTART_SCRIPT} sigkill ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@)
flapsim_cli_test(cfd_sigint_writes_a_restart_file_and_an_interrupted_summary 0 [[^$]]
  -- bash ${RESTART_SCRIPT} sigint ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@)
flapsim_cli_test(cfd_restart_without_a_checkpoint_is_named 1 [[^flapsim: error: .*/run: no checkpoint\.h5 to restart from]]
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --restart @TMP@/run)
flapsim_cli_test(cfd_restart_with_another_time_step_is_named 1
  [[checkpoint\.h5: the checkpoint's time step is 0\.25 s, the case's 0\.5 s: a restart keeps the step]]
  --pre "${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml -q --out @TMP@/run --set=blocks.background.generate.cells=[48,24] --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8 --set time.step=0.25s --set time.end=1s --set checkpoint.every=2"
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --restart @TMP@/run "--set=blocks.background.generate.cells=[48,24]"
     --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8 --set time.step=0.5s --set time.end=2s)
flapsim_cli_test(cfd_checkpoint_of_a_steady_run_is_an_error 1 [[checkpoint\.every: restart files are written by unsteady runs]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run --set checkpoint.every=10)
flapsim_cli_test(plot_flow_run_draws_residuals_and_fields 0 [[^$]] --stdout [[flow\.png]]
  --pre "${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run -q --set=blocks.cavity.generate.cells=[12,12]"
  --check "test -s @TMP@/run/plots/residuals.png && test -s @TMP@/run/plots/flow.png"
  -- ${FLAPSIM} plot @TMP@/run)

# --- flapsim fsi (issue 12): a wing section pitching in the flow ---------------------------------
set(FSI ${PROJECT_SOURCE_DIR}/cases/fsi)
# The CI's end-to-end coupled run: the shipped air section, coarse, a quarter of a cycle.
set(FSI_COARSE --set time.cycles=0.25 --set time.steps_per_cycle=120 --set flow.blocks.wing.generate.n_around=32
  --set flow.blocks.wing.generate.n_radial=16 --set flow.blocks.wing.generate.growth=1.3 --set output.every=15)
flapsim_cli_test(fsi_passive_section_writes_the_run_directory 0 [[pitch oscillation|sub-iterations per step]]
  --check [[head -1 @TMP@/run/timeseries.csv | grep -q '^t\[s\],phi\[rad\].*theta\[rad\].*lift\[N/m\].*tau_hinge\[N\*m/m\].*qs_lift\[N/m\].*qs_tau_hinge' && test $(wc -l < @TMP@/run/timeseries.csv) -eq 32 && test $(wc -l < @TMP@/run/residuals.csv) -eq 31 && head -1 @TMP@/run/forces.csv | grep -q 'wing/wall_pressure_fx' && test -s @TMP@/run/wing.pvd && test $(ls @TMP@/run/fields | wc -l) -eq 3 && grep -q '"status": "ok"' @TMP@/run/summary.json && grep -q '"kind": "fsi"' @TMP@/run/summary.json && test -s @TMP@/run/case.yaml]]
  -- ${FLAPSIM} fsi ${FSI}/passive_section_air.yaml --out @TMP@/run ${FSI_COARSE})
flapsim_cli_test(fsi_progress_names_step_cycle_pitch_and_time_left 0 [[^step +10/30  t = .* cycle 0\.08  pitch .* deg  sub-it  1 .* left [0-9]+ s$]]
  -- ${FLAPSIM} fsi ${FSI}/passive_section_air.yaml --out @TMP@/run ${FSI_COARSE})
flapsim_cli_test(fsi_plot_draws_the_section_and_the_flow 0 [[^$]] --stdout [[section\.png]] --stdout [[flow\.png]]
  --pre "${FLAPSIM} fsi ${FSI}/passive_section_air.yaml --out @TMP@/run -q --set time.cycles=0.05 --set time.steps_per_cycle=120 --set flow.blocks.wing.generate.n_around=32 --set flow.blocks.wing.generate.n_radial=16 --set flow.blocks.wing.generate.growth=1.3"
  --check "test -s @TMP@/run/plots/section.png && test -s @TMP@/run/plots/residuals.png"
  -- ${FLAPSIM} plot @TMP@/run)
# Restart files of coupled runs: the staggered air section (the moment extrapolation's samples)
# and the strongly coupled water ellipse (BDF2's previous pitch), each stopped half-way and
# restarted, equal the uninterrupted run bit for bit (tests/cli/restart_test.sh).
flapsim_cli_test(fsi_staggered_section_restart_equals_the_uninterrupted_run 0 [[^$]]
  -- bash ${RESTART_SCRIPT} fsi ${FLAPSIM} ${FSI}/passive_section_air.yaml @TMP@ time.cycles 0.125 0.25
     --set time.steps_per_cycle=120 --set flow.blocks.wing.generate.n_around=32 --set flow.blocks.wing.generate.n_radial=16
     --set flow.blocks.wing.generate.growth=1.3 --set output.every=15 --set checkpoint.every=10)
flapsim_cli_test(fsi_strong_water_restart_equals_the_uninterrupted_run 0 [[^$]]
  -- bash ${RESTART_SCRIPT} fsi ${FLAPSIM} ${FSI}/ellipse_free_decay.yaml @TMP@ time.end 10ms 20ms
     --set flow.blocks.wing.generate.n_around=32 --set flow.blocks.wing.generate.n_radial=12 --set checkpoint.every=4)
flapsim_cli_test(fsi_sigint_stops_a_coupled_run_that_then_restarts_exactly 0 [[^$]]
  -- bash ${RESTART_SCRIPT} fsi-sigint ${FLAPSIM} ${FSI}/passive_section_air.yaml @TMP@ ${FSI_COARSE}
  --set time.cycles=1 --set checkpoint.every=10)  # 120 steps: still stepping when SIGINT comes
flapsim_cli_test(fsi_restart_without_a_checkpoint_is_named 1 [[^flapsim: error: .*/run: no checkpoint\.h5 to restart from]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --restart @TMP@/run)
flapsim_cli_test(fsi_staggered_water_diverges_and_keeps_its_results 1
  [[^flapsim: error: coupled pitch diverged at t = 0\.0[0-9]+ s: .*use coupling\.scheme: strong]]
  --check [[grep -q '"status": "failed"' @TMP@/run/summary.json && test $(wc -l < @TMP@/run/timeseries.csv) -gt 20 && test -s @TMP@/run/fields/wing_000000.vtu && ! grep -qi nan @TMP@/run/timeseries.csv]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set coupling.scheme=staggered)
flapsim_cli_test(fsi_unconverged_subiterations_stop_naming_the_time 1
  [[^flapsim: error: coupling sub-iterations did not converge at t = 0\.00125 s]]
  --check [[grep -q '"status": "failed"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set coupling.max_subiterations=1 --set coupling.tolerance=1e-12)
flapsim_cli_test(fsi_section_block_with_a_motion_is_refused 1 [[flow\.block: block 'wing' has a motion of its own]]
  --check [[test ! -e @TMP@/run]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run
     "--set=flow.blocks.wing.motion={rotation: {angle: {amplitude: 1 deg, frequency: 1 Hz}}}")
flapsim_cli_test(fsi_unknown_section_key_is_named 1 [[unknown key 'section\.stifness'.*known here: .*stiffness]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set section.stifness=1)
flapsim_cli_test(fsi_unknown_flow_key_is_named_in_the_flow_case 1 [[flow\.case: --set solver\.outer_iterationz=3: unknown key]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set flow.solver.outer_iterationz=3)
flapsim_cli_test(fsi_steady_flow_case_is_refused 1 [[flow\.case: .*ellipse_section_flow\.yaml is a steady flow case]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set flow.time.scheme=steady)
flapsim_cli_test(fsi_unknown_patch_is_named 1 [[flow\.patches: block 'wing' has no patch 'tip']]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run "--set=flow.patches=[tip]")
flapsim_cli_test(fsi_non_physical_inertia_is_named 1 [[section\.inertia: non-physical value -1 kg\*m]]
  -- ${FLAPSIM} fsi ${FSI}/ellipse_free_decay.yaml --out @TMP@/run --set section.inertia=-1)
flapsim_cli_test(help_lists_fsi 0 [[^$]] --stdout [[^ +fsi +]] -- ${FLAPSIM} --help)
# The 3D wing (`wing:`): a coarse wing block, three steps from the stroke reversal, then its plot.
set(FSI_WING_COARSE "--set flow.blocks.wing.generate.cells_per_chord=3 --set flow.blocks.wing.generate.margin=5mm --set flow.blocks.background.generate.lo=[-0.010,-0.008,-0.008] --set flow.blocks.background.generate.hi=[0.008,0.024,0.024] --set flow.blocks.background.generate.cells=[18,32,32] --set time.cycles=0.015")
flapsim_cli_test(fsi_wing_3d_writes_the_wing_tier_columns_and_its_plot 0 [[^$]] --stdout [[wing\.png]]
  --pre "${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run -q ${FSI_WING_COARSE}"
  --check [[head -1 @TMP@/run/timeseries.csv | grep -q '^t\[s\],phi\[rad\],theta\[rad\].*lift\[N\],drag\[N\],force_normal\[N\],tau_aero_pitch\[N\*m\].*tau_drive\[N\*m\].*power\[W\].*lift_total\[N\].*moment_z\[N\*m\].*qs_lift\[N\].*qs_tau_aero_pitch' && test $(wc -l < @TMP@/run/timeseries.csv) -eq 5 && head -1 @TMP@/run/residuals.csv | grep -q momentum_z && head -1 @TMP@/run/forces.csv | grep -q 'wing/wall_pressure_fz\[N\].*wing/wall_m_pitch' && grep -q '"status": "ok"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} plot @TMP@/run)
set_tests_properties(cli.fsi_wing_3d_writes_the_wing_tier_columns_and_its_plot PROPERTIES LABELS "cli;cfd_validation" TIMEOUT 600)
# A wing whose motion leaves its background: the error names the time, the blocks and the point;
# the steps before it stay on disk with a failed summary.
flapsim_cli_test(fsi_wing_leaving_its_background_stops_naming_the_time_and_block 1
  [[moving the blocks to t = 0\.0001 s: hole cutting: block 'wing' reaches outside block 'background']]
  --check [[test $(wc -l < @TMP@/run/timeseries.csv) -eq 3 && grep -q '"status": "failed"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run -q --set flow.blocks.wing.generate.cells_per_chord=3
     --set flow.blocks.wing.generate.margin=5mm --set=flow.blocks.background.generate.lo=[-0.010,-0.008,-0.008]
     --set=flow.blocks.background.generate.hi=[0.008,0.024,0.006] --set=flow.blocks.background.generate.cells=[18,32,14]
     --set time.start=0s --set time.cycles=0.05)
set_tests_properties(cli.fsi_wing_leaving_its_background_stops_naming_the_time_and_block PROPERTIES LABELS "cli;cfd_validation" TIMEOUT 600)
flapsim_cli_test(fsi_wing_case_with_section_keys_is_refused 1 [[section: a 3D wing case \('wing:'\) takes its structure]]
  -- ${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run "--set=section={inertia: 1}")
flapsim_cli_test(fsi_wing_in_a_2d_flow_is_refused 1 [[flow\.block: block 'wing' is 2D. a 3D wing \('wing:'\) needs a 3D flow]]
  -- ${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run --set flow.case=section_air_flow.yaml)
flapsim_cli_test(fsi_wing_unknown_wing_case_key_is_named_in_the_wing_case 1 [[wing\.case: --set hinge\.stifness=1: unknown key]]
  -- ${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run --set wing.hinge.stifness=1)
flapsim_cli_test(fsi_wing_hinge_axis_along_the_stroke_axis_is_refused 1 [[wing\.hinge_axis: must be normal to stroke_axis]]
  -- ${FLAPSIM} fsi ${FSI}/mav1_wing_passive_3d.yaml --out @TMP@/run "--set=wing.hinge_axis=[1, 0, 0]")
flapsim_cli_test(cfd_flapping_plate_wing_3d_runs_on_overset_grids 0 [[grid motion and overset assembly: [0-9.]+ % of the run time]]
  --check [[test -s @TMP@/run/wing.pvd && test $(wc -l < @TMP@/run/forces.csv) -eq 4 && grep -q '"status": "ok"' @TMP@/run/summary.json]]
  -- ${FLAPSIM} cfd ${CFD}/flapping_plate_wing_3d.yaml --out @TMP@/run --set time.end=0.04 --set solver.outer_iterations=8)
flapsim_cli_test(cfd_failed_assembly_mid_run_names_the_time_and_keeps_results 1
  [[^flapsim: error: .*flapping_plate_wing_3d\.yaml: moving the blocks to t = 0\.12 s: overset assembly: .*orphan]]
  --check [[grep -q '"status": "failed"' @TMP@/run/summary.json && grep -q '"steps": 5' @TMP@/run/summary.json && test -s @TMP@/run/fields/wing_000005.vtu && test $(wc -l < @TMP@/run/forces.csv) -eq 7]]
  -- ${FLAPSIM} cfd ${CFD}/flapping_plate_wing_3d.yaml --out @TMP@/run --set time.end=0.5 --set solver.outer_iterations=2
     --set blocks.wing.motion.flap.amplitude=80deg)

# --- flapsim calibrate (issue 12, item 7): QS coefficients fitted to force histories ------------
set(CALIB ${PROJECT_SOURCE_DIR}/cases/calibrate)
list(JOIN FSI_COARSE " " FSI_COARSE_TEXT)
set(P4_RUN "${FLAPSIM} wing ${SHIPPED} --out @TMP@/p4 -q --set time.cycles=3")
set(JSON_CHECK "python3 ${CMAKE_CURRENT_SOURCE_DIR}/json_check.py")
set(P4_TRUTH "dict(CL1=1.0,CL2=0.85,CD_max=3.4,C_rot=1.0,C_rd=2.0,C_add=1.0,x_rot=0.5,cop_offset=0.25,cop_slope=0.4)")
# The agglomeration multigrid (issue 14, Sec. 4.2.2; the default pressure preconditioner) gives
# the forces of the BoomerAMG run (the former default) to the outer iterations' tolerance.
flapsim_cli_test(cfd_agglomeration_multigrid_gives_the_boomeramg_forces_on_overset_grids 0 [[converged in]]
  --pre "${FLAPSIM} cfd ${CFD}/cavity_overset_cylinder.yaml -q --out @TMP@/ref --set=blocks.background.generate.cells=[60,60] --set blocks.cylinder.generate.n_around=64 --set blocks.cylinder.generate.n_radial=16 --set solver.pressure_solver.preconditioner=amg --set solver.pressure_solver.setup_reuse=2"
  --check "${JSON_CHECK} @TMP@/run/summary.json \"'multigrid(W' in s['linear_solvers'] and 'boomeramg' in r['linear_solvers'] and s['linear_solves_not_converged'] == 0 and all(abs(a - b) < 1e-5 * abs(b) for a, b in zip(s['forces']['cylinder/wall']['force'][:2], r['forces']['cylinder/wall']['force'][:2]))\" @TMP@/ref/summary.json"
  -- ${FLAPSIM} cfd ${CFD}/cavity_overset_cylinder.yaml --out @TMP@/run "--set=blocks.background.generate.cells=[60,60]"
     --set blocks.cylinder.generate.n_around=64 --set blocks.cylinder.generate.n_radial=16
     --set solver.pressure_solver.preconditioner=multigrid)
# ... and as a solver of its own, with the V-cycle and the ILU(0) smoother, on a moving overset run.
flapsim_cli_test(cfd_agglomeration_multigrid_alone_runs_a_moving_overset_case 0 [[finished]]
  --check "${JSON_CHECK} @TMP@/run/summary.json \"s['status'] == 'ok' and s['linear_solvers'].endswith('pressure multigrid(V, ilu0 1+1)') and s['linear_solves_not_converged'] == 0\""
  -- ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run "--set=blocks.background.generate.cells=[48, 24]"
     --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8
     --set blocks.cylinder.generate.growth=1.2 --set blocks.cylinder.transition_width=0.1m --set time.step=0.5s --set time.end=5s
     "--set=solver.pressure_solver={method: multigrid, tolerance: 1e-6, multigrid: {cycle: V, smoother: ilu0}}")
flapsim_cli_test(cfd_multigrid_keys_without_the_multigrid_are_named 1
  [[solver\.pressure_solver\.multigrid: applies to method multigrid or preconditioner multigrid only]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run
     "--set=solver.pressure_solver={preconditioner: amg, multigrid: {cycle: W}}")
flapsim_cli_test(cfd_unknown_multigrid_cycle_is_named 1 [[solver\.pressure_solver\.multigrid\.cycle.*F]]
  -- ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml --out @TMP@/run
     "--set=solver.pressure_solver={preconditioner: multigrid, multigrid: {cycle: F}}")
flapsim_cli_test(calibrate_recovers_p4_from_a_qs_run_to_1e-6 0 [[objective|parameters converged]]
  --pre ${P4_RUN}
  --check "${JSON_CHECK} @TMP@/cal/summary.json \"all(abs(s['results']['parameters'][k]['value'] - v) < 1e-6 for k, v in ${P4_TRUTH}.items())\""
  --check [[grep -q 'name: "P4-recovered"' @TMP@/cal/preset.yaml && head -1 @TMP@/cal/fit_p4.csv | grep -q '^t\[s\],drag_data\[N\],drag_start\[N\],drag_fit\[N\]']]
  -- ${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml @TMP@/p4 --out @TMP@/cal)
flapsim_cli_test(calibrate_preset_file_flies_a_wing_case_like_the_preset 0 [[^$]]
  --pre ${P4_RUN}
  --pre "${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml @TMP@/p4 --out @TMP@/cal -q"
  --check [[python3 -c "import json,sys
a, b = (json.load(open(f))['results']['mean_lift[N]'] for f in ('@TMP@/p4/summary.json', '@TMP@/w/summary.json'))
sys.exit(0 if abs(a - b) < 1e-9 * abs(a) else 1)"]]
  -- ${FLAPSIM} wing ${SHIPPED} --out @TMP@/w -q --set time.cycles=3 --set aero.preset=@TMP@/cal/preset.yaml)
flapsim_cli_test(calibrate_plot_draws_data_and_both_fits 0 [[^$]] --stdout [[calibration_p4\.png]]
  --pre ${P4_RUN}
  --pre "${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml @TMP@/p4 --out @TMP@/cal -q"
  -- ${FLAPSIM} plot @TMP@/cal)
flapsim_cli_test(calibrate_inseparable_pair_is_named_and_the_summary_says_failed 1
  [[^flapsim: error: calibration: these histories cannot tell CL1, CD0 apart]]
  --pre ${P4_RUN}
  --check [[grep -q '"status": "failed"' @TMP@/cal/summary.json]]
  -- ${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml @TMP@/p4 --out @TMP@/cal "--set=fit=[CL1, CD0, C_rot]")
flapsim_cli_test(calibrate_unknown_coefficient_is_named 1 [[fit: unknown coefficient 'C_lift' \(known: CL1, CL2]]
  -- ${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml @TMP@/p4 --out @TMP@/cal "--set=fit=[C_lift]")
flapsim_cli_test(calibrate_without_histories_says_so 1 [[histories: no history to fit]]
  -- ${FLAPSIM} calibrate ${CALIB}/mav1_p4_from_qs.yaml --out @TMP@/cal)
flapsim_cli_test(calibrate_nan_in_data_names_file_line_and_column 1
  [[^flapsim: error: .*m\.csv:4: column 'lift\[N\]': 'nan' is not a finite number]]
  --pre "printf 't[s],phi[rad],theta[rad],lift[N]\\n0,0,0,1\\n1e-4,0.1,0.1,2\\n2e-4,0.2,0.2,nan\\n' > @TMP@/m.csv && printf 'start: {preset: P1}\\nfit: [CL2]\\nhistories:\\n  lab: {data: m.csv, wing: ${SHIPPED}}\\n' > @TMP@/c.yaml"
  -- ${FLAPSIM} calibrate @TMP@/c.yaml --out @TMP@/cal)
flapsim_cli_test(calibrate_missing_column_is_named 1 [[m\.csv: no column 'theta' \(columns: t\[s\], phi\[rad\], pitch\[rad\], lift\[N\]\)]]
  --pre "printf 't[s],phi[rad],pitch[rad],lift[N]\\n0,0,0,1\\n' > @TMP@/m.csv && printf 'start: {preset: P1}\\nfit: [CL2]\\nhistories:\\n  lab: {data: m.csv, wing: ${SHIPPED}}\\n' > @TMP@/c.yaml"
  -- ${FLAPSIM} calibrate @TMP@/c.yaml --out @TMP@/cal)
flapsim_cli_test(calibrate_too_short_window_is_named 1 [[histories\.p4: .*timeseries\.csv: 5 samples in the window \[0\.02, 0\.0202\] s: need at least 10]]
  --pre ${P4_RUN}
  --pre [[printf 'start: {preset: P1}\nfit: [CL2]\nhistories:\n  p4: {run: p4, from: 20 ms, to: 20.2 ms}\n' > @TMP@/c.yaml]]
  -- ${FLAPSIM} calibrate @TMP@/c.yaml --out @TMP@/cal)
flapsim_cli_test(calibrate_fits_a_coupled_cfd_section 0 [[airqs|section.*hinge_moment: rms error]]
  --pre "${FLAPSIM} fsi ${FSI}/passive_section_air.yaml --out @TMP@/section -q ${FSI_COARSE_TEXT}"
  --check "${JSON_CHECK} @TMP@/cal/summary.json \"s['results']['objective'] < s['results']['objective_start'] and len(s['results']['channels']) == 3\""
  -- ${FLAPSIM} calibrate ${CALIB}/section_air_from_cfd.yaml @TMP@/section --out @TMP@/cal)
flapsim_cli_test(help_lists_calibrate 0 [[^$]] --stdout [[^ +calibrate +]] -- ${FLAPSIM} --help)

# --- 3D wing blocks from the wing tier's planform (issue 12, item 3) -----------------------------
# The MAV I wing at 10 deg in a steady stream, on a coarser wing block (4 cells per mean chord):
# SIMPLE converges on its prisms, hexahedra, pyramids and gmsh tetrahedra, with no chained donors.
flapsim_cli_test(cfd_wing_block_from_the_wing_case_converges 0 [[converged in]]
  --check "${JSON_CHECK} @TMP@/run/summary.json \"s['converged'] and s['mesh_quality']['chained_donors'] == 0 and s['forces']['wing/wall']['cl'] > 0.1 and s['forces']['wing/wall']['cd'] > 0.05\""
  -- ${FLAPSIM} cfd ${CFD}/mav1_wing_steady_3d.yaml --out @TMP@/run --set blocks.wing.generate.cells_per_chord=4)
set_tests_properties(cli.cfd_wing_block_from_the_wing_case_converges PROPERTIES LABELS "cli;cfd_validation" TIMEOUT 600)
flapsim_cli_test(cfd_wing_block_margin_below_its_layers_is_named 1
  [[blocks\.wing\.generate: wing_block: margin 0\.0005 m leaves no room for tetrahedra beyond the .* of prism layers]]
  -- ${FLAPSIM} cfd ${CFD}/mav1_wing_steady_3d.yaml --out @TMP@/run --set blocks.wing.generate.margin=0.5mm)
# An overlap thinner than the cells: receivers interpolate from receivers (the run that diverged).
flapsim_cli_test(cfd_overlap_thinner_than_the_cells_warns_of_chained_donors 0
  [[fringe cells interpolate from cells that are themselves fringe cells.*widen the child's transition_width]]
  --check "${JSON_CHECK} @TMP@/run/summary.json \"s['mesh_quality']['chained_donors'] > 100\""
  -- ${FLAPSIM} cfd ${CFD}/mav1_wing_steady_3d.yaml --out @TMP@/run --set blocks.wing.transition_width=0.4mm
     --set solver.outer_iterations=1 --set blocks.wing.generate.cells_per_chord=4)

# Parallel runs (issue 14): mpirun -np 2 against one rank, and what goes wrong on several ranks.
set(PARALLEL_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/parallel_test.sh)
find_program(MPIRUN_PROGRAM NAMES mpirun REQUIRED)
set(MPIRUN2 ${MPIRUN_PROGRAM} --oversubscribe --allow-run-as-root -np 2)
set(COARSE_MOVING_CYLINDER "--set=blocks.background.generate.cells=[48, 24]"
  --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8
  --set blocks.cylinder.generate.growth=1.2 --set blocks.cylinder.transition_width=0.1m --set time.step=0.25s)
flapsim_cli_test(cfd_two_ranks_give_the_one_rank_fields_of_a_steady_cavity 0 [[^$]]
  --stdout [[1 and 2 ranks agree]]
  -- bash ${PARALLEL_SCRIPT} ${FLAPSIM} ${CFD}/cavity_re100.yaml @TMP@ 1e-6 "--set=blocks.cavity.generate.cells=[24, 24]")
flapsim_cli_test(cfd_two_ranks_give_the_one_rank_forces_of_the_moving_overset_cylinder 0 [[^$]]
  --stdout [[1 and 2 ranks agree]]
  -- bash ${PARALLEL_SCRIPT} ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@ 1e-4 ${COARSE_MOVING_CYLINDER}
     --set time.end=5s)
flapsim_cli_test(cfd_two_ranks_with_hypre_give_the_one_rank_forces 0 [[^$]]
  --stdout [[1 and 2 ranks agree]]
  -- bash ${PARALLEL_SCRIPT} ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@ 1e-4 ${COARSE_MOVING_CYLINDER}
     --set time.end=2.5s --set solver.pressure_solver.preconditioner=amg)
flapsim_cli_test(cfd_two_ranks_give_the_one_rank_forces_of_the_nested_ellipse 0 [[^$]]
  --stdout [[1 and 2 ranks agree]]
  -- bash ${PARALLEL_SCRIPT} ${FLAPSIM} ${CFD}/elliptic_wing_2d.yaml @TMP@ 1e-4 --set time.end=0.03s
     --set solver.first_step_outer_iterations=20)
# Three nested moving blocks: the moving cylinder's code path with one more level; 40 s under the
# sanitizers, so in the Release phase only (label cfd_validation).
set_tests_properties(cli.cfd_two_ranks_give_the_one_rank_forces_of_the_nested_ellipse PROPERTIES
  LABELS "cli;cfd_validation")
# The same for the BoomerAMG comparison and the 2-rank restart (17 s and 36 s under the
# sanitizers): the distributed hypre solver and the face gathering run there in
# cfd_parallel.two_ranks and the 2-rank comparisons.
set_tests_properties(cli.cfd_two_ranks_with_hypre_give_the_one_rank_forces PROPERTIES LABELS "cli;cfd_validation")
flapsim_cli_test(cfd_two_ranks_restart_equals_the_uninterrupted_two_rank_run 0 [[^$]]
  -- env "LAUNCH=${MPIRUN_PROGRAM} --oversubscribe --allow-run-as-root -np 2"
     bash ${RESTART_SCRIPT} equal ${FLAPSIM} ${CFD}/moving_cylinder.yaml @TMP@)
set_tests_properties(cli.cfd_two_ranks_restart_equals_the_uninterrupted_two_rank_run PROPERTIES
  LABELS "cli;cfd_validation")
flapsim_cli_test(cfd_more_ranks_than_cells_are_named 1 [[^flapsim: error: 3 ranks for 2 cells]]
  --check [[test $(grep -c 'flapsim: error' @TMP@/.stderr) -eq 1]]
  -- ${MPIRUN_PROGRAM} --oversubscribe --allow-run-as-root -np 3 ${FLAPSIM} cfd ${CFD}/cavity_re100.yaml
     --out @TMP@/run "--set=blocks.cavity.generate.cells=[2, 1]")
flapsim_cli_test(cfd_two_ranks_diverging_stop_with_one_message_and_keep_the_results 1
  [[^flapsim: error: flow solver: the run diverged in step [0-9]+]]
  --check [[test $(grep -c 'flapsim: error' @TMP@/.stderr) -eq 1 && grep -q '"status": "failed"' @TMP@/run/summary.json && test $(wc -l < @TMP@/run/residuals.csv) -gt 15]]
  -- ${MPIRUN2} ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run -q "--set=blocks.background.generate.cells=[48, 24]"
     --set blocks.cylinder.generate.n_around=32 --set blocks.cylinder.generate.n_radial=8
     --set blocks.cylinder.generate.growth=1.2 --set time.step=0.25s --set time.end=10s)
flapsim_cli_test(cfd_a_rank_failing_alone_ends_the_job_naming_its_rank nonzero
  [[^flapsim: rank 0 of 2: error: .*residuals\.csv: cannot write]]
  --pre "mkdir -p @TMP@/run/residuals.csv"
  -- ${MPIRUN2} ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run -q ${COARSE_MOVING_CYLINDER}
     --set time.end=100s)
flapsim_cli_test(cfd_multigrid_alone_on_two_ranks_names_the_key_and_the_alternative 1
  [[pressure_solver.*method.*runs on one rank.*preconditioner multigrid]]
  -- ${MPIRUN2} ${FLAPSIM} cfd ${CFD}/moving_cylinder.yaml --out @TMP@/run -q ${COARSE_MOVING_CYLINDER}
     --set solver.pressure_solver.method=multigrid)
flapsim_cli_test(fsi_on_two_ranks_is_refused_naming_what_runs_in_parallel 1
  [[^flapsim: error: flapsim fsi runs on one rank, this job has 2: .*flapsim cfd]]
  -- ${MPIRUN2} ${FLAPSIM} fsi ${FSI}/passive_section_air.yaml --out @TMP@/run)
set_tests_properties(cli.cfd_two_ranks_give_the_one_rank_fields_of_a_steady_cavity
  cli.cfd_two_ranks_give_the_one_rank_forces_of_the_moving_overset_cylinder
  cli.cfd_two_ranks_with_hypre_give_the_one_rank_forces cli.cfd_more_ranks_than_cells_are_named
  cli.cfd_two_ranks_restart_equals_the_uninterrupted_two_rank_run
  cli.cfd_two_ranks_give_the_one_rank_forces_of_the_nested_ellipse
  cli.cfd_two_ranks_diverging_stop_with_one_message_and_keep_the_results
  cli.cfd_a_rank_failing_alone_ends_the_job_naming_its_rank
  cli.cfd_multigrid_alone_on_two_ranks_names_the_key_and_the_alternative
  cli.fsi_on_two_ranks_is_refused_naming_what_runs_in_parallel PROPERTIES PROCESSORS 2
  # Sanitizer builds: Open MPI's PMIx event-loop thread under mpirun leaves 32 bytes whose only
  # named frame (libevent, tests/lsan.supp) the fast unwinder does not record.
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0:fast_unwind_on_malloc=0")
