find_package(GTest REQUIRED)
include(GoogleTest)

function(dpm_add_unit_test NAME)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} PRIVATE dpm_kernel GTest::gtest_main)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60)
endfunction()

dpm_add_unit_test(OutputTests OutputTests.cpp)

# Self-tests: a driver run compared with stored reference output (Tests/Reference/NAME.json).
function(dpm_add_selftest NAME DRIVER)
  add_test(NAME selftest.${NAME}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_selftest.sh $<TARGET_FILE:${DRIVER}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/Reference/${NAME}.json ${CMAKE_CURRENT_BINARY_DIR}/selftest/${NAME} ${ARGN})
endfunction()

dpm_add_selftest(ParticleWallImpactNormal ParticleWallImpact --speed 0.1)
dpm_add_selftest(ParticleWallImpactOblique ParticleWallImpact --speed 0.1 --angle 40 --spin 2000 --mu-s 0.3 --mu-r 0.05)
dpm_add_selftest(ParticleWallImpactAdhesive ParticleWallImpact --speed 0.02 --surface-energy 4e-4 --mu-s 0.5)
dpm_add_selftest(ParticleParticleCollisionUnequal ParticleParticleCollision --radius 28e-6 --radius2 12e-6 --speed 0.2 --angle 20 --mu-s 0.5 --mu-r 0.1)
dpm_add_selftest(ParticleParticleCollisionTimeRestitution ParticleParticleCollision --collision-time 1e-5 --restitution 0.4 --speed 0.1)
# the contact begins within the first time step: the velocity before it is still the impact speed
dpm_add_selftest(ParticleWallImpactContactInFirstStep ParticleWallImpact --speed 0.1 --gap 1e-6)
dpm_add_selftest(ParticleParticleCollisionContactInFirstStep ParticleParticleCollision --speed 0.1 --gap 1e-6)
# Chung & Ooi (2011) with Hertz-Mindlin (docs/verification.md): single runs against stored references
# (test 1 glass pair at 2 x 10 m/s; test 2 Al alloy on the rigid plane; test 4 Al oxide at 45 deg, gross
# sliding; test 6 Al alloy with backspin only at x = 0.6, gross sliding; test 8 Al alloy on the 1000x
# sphere at x = 1.52, microslip), and the whole benchmark's script with --quick (about 5 s).
set(DPM_HERTZ --normal hertz --time-step-ratio 0.01)
set(DPM_AL_ALLOY --youngs-modulus 7e10 --poisson-ratio 0.33 --density 2700)
dpm_add_selftest(ChungOoiTest1Glass ParticleParticleCollision ${DPM_HERTZ} --youngs-modulus 4.8e10 --poisson-ratio 0.2
                 --density 2800 --radius 0.01 --speed 20 --restitution 1)
dpm_add_selftest(ChungOoiTest2AlAlloy ParticleWallImpact ${DPM_HERTZ} --youngs-modulus 7e10 --poisson-ratio 0.3
                 --density 2699 --radius 0.1 --speed 0.2 --restitution 1 --time-max 0.02)
dpm_add_selftest(ChungOoiTest4Angle45 ParticleWallImpact ${DPM_HERTZ} --youngs-modulus 3.8e11 --poisson-ratio 0.23
                 --density 4000 --radius 2.5e-3 --speed 3.9 --angle 45 --mu-s 0.092 --restitution 0.98)
dpm_add_selftest(ChungOoiTest6Backspin ParticleWallImpact ${DPM_HERTZ} ${DPM_AL_ALLOY} --radius 0.1 --speed 0.2
                 --spin -7 --mu-s 0.4 --restitution 0.5 --time-max 0.02)
dpm_add_selftest(ChungOoiTest8Microslip ParticleParticleCollision ${DPM_HERTZ} ${DPM_AL_ALLOY} --radius 0.1
                 --radius2 0.5 --density2 2.7e6 --youngs-modulus2 7e13 --speed 0.2 --spin -2.76
                 --mu-s 0.4 --restitution 0.5 --time-max 0.03)
add_test(NAME verification.ChungOoi
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/Drivers/SelfTests/chung_ooi.py --quick --build ${PROJECT_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/verification/chung-ooi
                 --markdown ${CMAKE_CURRENT_BINARY_DIR}/verification/chung-ooi/table.md)
dpm_add_selftest(SphereOnPlaneSliding SphereOnPlane --speed 0.01 --mu-s 0.3 --time-max 0.02)
dpm_add_selftest(SphereOnPlaneRollingResistance SphereOnPlane --speed 0.01 --spin 540.5405405405405 --mu-s 0.5 --mu-r 0.05 --time-max 0.05)
dpm_add_unit_test(ThreadDeterminismTests ThreadDeterminismTests.cpp)
dpm_add_unit_test(NeighbourListBlocksTests NeighbourListBlocksTests.cpp)
dpm_add_unit_test(ContactLawTests ContactLawTests.cpp)
# The Hertz family (Hertz, Mindlin, CDT, simplified JKR, E* and G*) against closed forms.
dpm_add_unit_test(HertzMindlinTests HertzMindlinTests.cpp)
dpm_add_unit_test(BoundaryTests BoundaryTests.cpp)
dpm_add_unit_test(KernelPhysicsTests KernelPhysicsTests.cpp)
dpm_add_unit_test(KernelBookkeepingTests KernelBookkeepingTests.cpp)
dpm_add_unit_test(KickSweepTests KickSweepTests.cpp)
dpm_add_unit_test(LinearPairPassTests LinearPairPassTests.cpp)
# The conventions of the paper's code: springs in the adhesion range (drop or freeze) at a wall and in
# a cohesive scene's energy budget, the per-species f_max of the linear adhesion.
dpm_add_unit_test(AdhesionConventionTests AdhesionConventionTests.cpp)
dpm_add_unit_test(WallTests WallTests.cpp)
dpm_add_unit_test(DrumWallTests DrumWallTests.cpp)
dpm_add_unit_test(DrumSurfaceTests DrumSurfaceTests.cpp)
target_link_libraries(DrumSurfaceTests PRIVATE dpm_analysis_drum)
dpm_add_unit_test(DrumAvalancheTests DrumAvalancheTests.cpp)
target_link_libraries(DrumAvalancheTests PRIVATE dpm_analysis_drum)
# The rotating drum (docs/rotating-drum.md): a tiny drum (about 190 particles of D50 = 100 um,
# 150 rpm, a few seconds) against its reference; bad options refused; 1 and 2 threads
# bit-identical; friction raises the dynamic angle (about 1 CPU minute). The speed check
# (drum_tests.py speeds, a drum of 20 D50 radius, about 2.5 CPU minutes) runs by hand.
set(DPM_DRUM_TINY --d10 85e-6 --d50 100e-6 --d90 115e-6 --d-min 80e-6 --d-max 120e-6 --eta-n 1.5e-5
    --drum-radius 0.75e-3 --drum-width 0.26e-3 --fill 0.35 --settle-time-max 0.04 --rpm 150
    --startup-revolutions 0.05 --measure-revolutions 0.1 --samples 5)
dpm_add_selftest(RotatingDrumTiny RotatingDrum ${DPM_DRUM_TINY})
add_test(NAME badinput.RotatingDrum COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/drum_tests.py badinput
         $<TARGET_FILE:RotatingDrum> ${CMAKE_CURRENT_BINARY_DIR}/drum/badinput)
add_test(NAME drum.FrictionRaisesTheAngle COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/drum_tests.py friction
         $<TARGET_FILE:RotatingDrum> ${CMAKE_CURRENT_BINARY_DIR}/drum/friction)
add_test(NAME reproducible.RotatingDrum
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reproducibility.sh $<TARGET_FILE:RotatingDrum>
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible/RotatingDrum ${DPM_DRUM_TINY})

# The spreading drivers on a tiny scene (about 400 particles, seconds): self-tests against stored
# reference output, and the same seed giving the same summary for 1 and 2 threads.
set(DPM_TINY_SCENE --width 0.2e-3 --length 1.6e-3 --powder-volume 0.016e-9 --heap-x-min 0.2e-3 --heap-x-max 0.6e-3
    --layer-x-min 0.6e-3 --layer-x-max 1.5e-3 --tool-speed 0.1 --mu-s 0.1 --mu-r 0.005)
dpm_add_selftest(BladeSpreadingTiny BladeSpreading ${DPM_TINY_SCENE})
dpm_add_selftest(RollerSpreadingTiny RollerSpreading ${DPM_TINY_SCENE} --bond-number 4)
# (Bo 4 with the springs frozen in the adhesion range, the spreading drivers' default, named here)
add_test(NAME reproducible.BladeSpreading
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reproducibility.sh $<TARGET_FILE:BladeSpreading>
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible/BladeSpreading ${DPM_TINY_SCENE} --bond-number 4
                 --adhesion-range-springs freeze)
# The adhesion conventions' defaults: freeze for the powder drivers, drop for the others, f_max per
# pair; the blade's default run equals an explicit freeze, and drop changes it (about 10 s).
add_test(NAME conventions.AdhesionDefaults
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/adhesion_defaults_test.py ${PROJECT_BINARY_DIR}/Drivers
                 ${CMAKE_CURRENT_BINARY_DIR}/conventions/defaults ${DPM_TINY_SCENE} --bond-number 4)
dpm_add_unit_test(CoarseGrainingTests CoarseGrainingTests.cpp)
target_link_libraries(CoarseGrainingTests PRIVATE dpm_analysis)
dpm_add_unit_test(LayerUniformityTests LayerUniformityTests.cpp)
target_link_libraries(LayerUniformityTests PRIVATE dpm_analysis)
dpm_add_unit_test(SlabSolidFractionTests SlabSolidFractionTests.cpp)
target_link_libraries(SlabSolidFractionTests PRIVATE dpm_analysis)

# The powder's friction against the tool and the substrate (--tool-mu-*, --substrate-mu-*): the pair
# constants of the real drivers (unit test), and short blade runs (Tests/wall_friction_test.py):
# explicit values equal to the powder's give a bit-identical run, other values another one, and
# friction on a wall alone switches the friction law on (about 12 s and 8 s).
dpm_add_unit_test(SpreadingFrictionTests SpreadingFrictionTests.cpp)
target_link_libraries(SpreadingFrictionTests PRIVATE dpm_spreading)
foreach(case same-or-different frictionless-powder)
  add_test(NAME wallfriction.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/wall_friction_test.py $<TARGET_FILE:BladeSpreading>
                   ${CMAKE_CURRENT_BINARY_DIR}/wallfriction ${case})
endforeach()

# Multi-layer spreading (docs/multilayer.md): two blade layers on the tiny scene against a stored
# reference (about 15 s); its first layer against a single BladeSpreading run with the same options,
# bit for bit (about 8 s more); and two roller layers killed after layer 1 and resumed with 2
# threads, bit-identical to a straight 1-thread run, whose first layer equals RollerSpreading's.
set(DPM_MULTILAYER_TINY ${DPM_TINY_SCENE} --settle-time-max 0.02)
dpm_add_selftest(MultiLayerSpreadingTiny MultiLayerSpreading ${DPM_MULTILAYER_TINY} --layers 2)
set_tests_properties(selftest.MultiLayerSpreadingTiny PROPERTIES FIXTURES_SETUP multilayer_tiny)
add_test(NAME multilayer.FirstLayerEqualsSingleSpread
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/multilayer_test.py first-layer
                 $<TARGET_FILE:BladeSpreading> ${CMAKE_CURRENT_BINARY_DIR}/selftest/MultiLayerSpreadingTiny
                 ${CMAKE_CURRENT_BINARY_DIR}/multilayer/first-layer ${DPM_MULTILAYER_TINY})
set_tests_properties(multilayer.FirstLayerEqualsSingleSpread PROPERTIES FIXTURES_REQUIRED multilayer_tiny)
add_test(NAME restart.MultiLayerSpreadingBetweenLayers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/multilayer_test.py restart
                 $<TARGET_FILE:MultiLayerSpreading> $<TARGET_FILE:RollerSpreading>
                 ${CMAKE_CURRENT_BINARY_DIR}/multilayer/restart ${DPM_MULTILAYER_TINY} --bond-number 4
                 --tool roller --layers 2)
# its hang guard may wait longer than the suite's default timeout on a loaded machine
set_tests_properties(restart.MultiLayerSpreadingBetweenLayers PROPERTIES TIMEOUT 1800)

# Killed with SIGKILL after a restart file and resumed: ends bit-identical to the run never stopped
# (with cohesion and the springs frozen in the adhesion range: they are carried through the restart).
add_test(NAME restart.RollerSpreadingKilledAndResumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh $<TARGET_FILE:RollerSpreading>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart/RollerSpreading ${DPM_TINY_SCENE} --bond-number 4
                 --adhesion-range-springs freeze)
dpm_add_unit_test(MasterCurveFitTests MasterCurveFitTests.cpp)
target_link_libraries(MasterCurveFitTests PRIVATE dpm_analysis)
dpm_add_unit_test(XdmfWriterTests XdmfWriterTests.cpp)
# Analysis: FitMasterCurve end to end, and Analysis/plot.py on a tiny blade run and on a short
# BouncingBall run (not a spreading run) (about 40 s).
add_test(NAME analysis.FitMasterCurve COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fit_master_curve_test.py $<TARGET_FILE:FitMasterCurve> ${CMAKE_CURRENT_BINARY_DIR}/analysis/fit_master_curve)
# Corrupt, truncated or repeated inputs of plot.py and FitMasterCurve: exit 2 with a message, no traceback.
add_test(NAME analysis.BadInput COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis_bad_input_test.py $<TARGET_FILE:FitMasterCurve> ${PROJECT_SOURCE_DIR}/Analysis/plot.py ${CMAKE_CURRENT_BINARY_DIR}/analysis/bad_input)
add_test(NAME analysis.plot COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.py $<TARGET_FILE:BladeSpreading> $<TARGET_FILE:BouncingBall> ${PROJECT_SOURCE_DIR}/Analysis/plot.py $<TARGET_FILE:FitMasterCurve> ${CMAKE_CURRENT_BINARY_DIR}/analysis/plot ${DPM_TINY_SCENE})
# MeasureLayer: a finished run's uniformity again, its own settings bit for bit, another width, bad input.
add_test(NAME analysis.MeasureLayer COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/measure_layer_test.py $<TARGET_FILE:BladeSpreading> $<TARGET_FILE:MeasureLayer> ${CMAKE_CURRENT_BINARY_DIR}/analysis/measure_layer ${DPM_TINY_SCENE})

# The Study tool (Study/): Table 2 expansion, study-file errors, a fake driver (failures, a
# killed case resumed or rerun, collection); archives (study.archive); the tiny study run locally
# with one case killed by SIGKILL and resumed (about 1 min); the same study through a local SLURM
# cluster (77: skipped).
add_test(NAME study.unit COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_tests.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME study.archive COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_archive_tests.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME study.local_tiny COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_local_tiny_test.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# the multilayer preset on the tiny scene (2 layers, both tools; about 20 s on 2 cores)
add_test(NAME study.multilayer COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_multilayer_test.py
                                ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${DPM_MULTILAYER_TINY})
add_test(NAME study.slurm_tiny COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_slurm_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(study.slurm_tiny PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(study.local_tiny study.slurm_tiny study.multilayer PROPERTIES RESOURCE_LOCK study_two_cores)
# Study calibrate (Study/calibrate.py, root_bracket.py): the root finder on known functions; a value
# recovered from its own result (ParticleWallImpact; the fake driver with noise); a target out of
# reach; resuming without rerunning a finished case; bad input; a calibration on the local SLURM cluster.
set(calibrate_tests ${CMAKE_CURRENT_SOURCE_DIR}/study_calibrate_tests.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# The validation report's verdicts on synthetic results that obey, or break, the paper's statements.
add_test(NAME study.validation_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation_report_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/study/validation_report)
add_test(NAME study.calibrate_root_finder COMMAND /usr/bin/python3 ${calibrate_tests} RootFinder)
add_test(NAME study.calibrate_recovers COMMAND /usr/bin/python3 ${calibrate_tests} Recovers)
add_test(NAME study.calibrate_unreachable COMMAND /usr/bin/python3 ${calibrate_tests} Unreachable)
add_test(NAME study.calibrate_resume COMMAND /usr/bin/python3 ${calibrate_tests} Resume)
add_test(NAME study.calibrate_bad_input COMMAND /usr/bin/python3 ${calibrate_tests} BadInput)
add_test(NAME study.calibrate_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_calibrate_slurm_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(study.calibrate_slurm PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(study.calibrate_recovers study.calibrate_resume study.calibrate_slurm PROPERTIES RESOURCE_LOCK study_two_cores)

# Hard cases (Tests/hard_cases.py): finite values, overlap below 1 % or a stop with a message,
# no energy gained beyond the walls' work.
foreach(case cohesion-bo15 cohesion-bo50 rolling-0.4 speed-100mm speed-500mm roller-pinch smallest-on-substrate
             smallest-pair heap-at-rest time-step-near-limit)
  add_test(NAME hardcase.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hard_cases.py ${PROJECT_BINARY_DIR}/Drivers
                   ${CMAKE_CURRENT_BINARY_DIR}/hardcase ${case})
endforeach()

# Bad input: exit 2, a message naming the option and the allowed range, no output left behind.
add_test(NAME badinput.RefusedWithMessages
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py ${PROJECT_BINARY_DIR}/Drivers
                 ${CMAKE_CURRENT_BINARY_DIR}/badinput)
# Drivers/Benchmarks/RestitutionAccuracy.py on a short sweep (the restitution with either dashpot velocity).
add_test(NAME benchmark.RestitutionAccuracyQuick COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restitution_accuracy_test.py ${PROJECT_SOURCE_DIR}/Drivers/Benchmarks/RestitutionAccuracy.py ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/benchmark/restitution_accuracy)
add_test(NAME benchmark.AccuracyCostTiny COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_cost_test.py ${PROJECT_SOURCE_DIR}/Drivers/Benchmarks/AccuracyCost.py $<TARGET_FILE:BladeSpreading> ${CMAKE_CURRENT_BINARY_DIR}/benchmark/accuracy_cost)

# The dissipated energy split by cause (normal dashpot, sliding, rolling) against closed forms.
add_test(NAME energy.DissipationByCause
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dissipation_channels.py ${PROJECT_BINARY_DIR}/Drivers
                 ${CMAKE_CURRENT_BINARY_DIR}/dissipation)

# The include layers (docs/architecture.md): no include from a lower layer to a higher one.
add_test(NAME layers.NoUpwardInclude COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})
# Particles added during a run (an insertion boundary, a hook): budget, thread independence.
dpm_add_unit_test(InsertionTests InsertionTests.cpp)

# The pouring example (Drivers/Examples/PouringOntoPlate, docs/writing-a-driver.md) on a small
# plate: its self-test, 1 and 2 threads alike, and killed mid-pour then resumed bit-identically.
set(DPM_POURING_SCENE --width 0.3e-3 --powder-volume 0.008e-9 --pour-rate 2e-9 --pour-height 0.3e-3 --mu-s 0.5
    --mu-r 0.1 --surface-energy 1e-4 --time-max 0.03)
dpm_add_selftest(PouringOntoPlateSmall PouringOntoPlate ${DPM_POURING_SCENE})
add_test(NAME reproducible.PouringOntoPlate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reproducibility.sh $<TARGET_FILE:PouringOntoPlate>
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible/PouringOntoPlate ${DPM_POURING_SCENE})
add_test(NAME restart.PouringOntoPlateKilledAndResumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh $<TARGET_FILE:PouringOntoPlate>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart/PouringOntoPlate --width 0.3e-3 --powder-volume 0.02e-9
                 --pour-rate 1.5e-9 --pour-height 0.3e-3 --mu-s 0.5 --mu-r 0.1 --surface-energy 1e-4 --time-max 0.03)
# The same with --dashpot-velocity predicted (the predicted velocities follow from the restart's
# velocities and forces; particles are added during the run).
add_test(NAME restart.PouringOntoPlatePredictedDashpotsKilledAndResumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh $<TARGET_FILE:PouringOntoPlate>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart/PouringOntoPlatePredicted --width 0.3e-3 --powder-volume 0.02e-9
                 --pour-rate 1.5e-9 --pour-height 0.3e-3 --mu-s 0.5 --mu-r 0.1 --surface-energy 1e-4 --time-max 0.03
                 --dashpot-velocity predicted)
# The same with Hertz-Mindlin, constant-torque rolling and the simplified JKR (the history of every
# slot model through rebuilds, reorders and restarts).
set(DPM_POURING_HERTZ --normal hertz --youngs-modulus 1.4e6 --poisson-ratio 0.34 --restitution 0.4
    --cohesion-energy-density 2.3e4)
set(DPM_POURING_HERTZ_SCENE --width 0.3e-3 --powder-volume 0.008e-9 --pour-rate 2e-9 --pour-height 0.3e-3
    --mu-s 0.5 --mu-r 0.1 --time-max 0.03 ${DPM_POURING_HERTZ})
dpm_add_selftest(PouringOntoPlateHertz PouringOntoPlate ${DPM_POURING_HERTZ_SCENE})
add_test(NAME reproducible.PouringOntoPlateHertz
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reproducibility.sh $<TARGET_FILE:PouringOntoPlate>
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible/PouringOntoPlateHertz ${DPM_POURING_HERTZ_SCENE})
add_test(NAME restart.PouringOntoPlateHertzKilledAndResumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh $<TARGET_FILE:PouringOntoPlate>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart/PouringOntoPlateHertz --width 0.3e-3 --powder-volume 0.02e-9
                 --pour-rate 1.5e-9 --pour-height 0.3e-3 --mu-s 0.5 --mu-r 0.1 --time-max 0.03 ${DPM_POURING_HERTZ})
# A guard's stop at step 0 (summary and HDF5 status), degenerate time steps refused before output.
dpm_add_unit_test(StopTests StopTests.cpp)
# No NaN or inf in any output file (an empty layer, an empty size class).
add_test(NAME output.NoNonFiniteValues COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/no_nonfinite_output.py
         $<TARGET_FILE:BladeSpreading> ${CMAKE_CURRENT_BINARY_DIR}/output/nonfinite)
# One run per output folder: earlier runs refused unless --overwrite or --restart, a live run's
# folder refused to a second run (Tests/output_folder_test.py).
add_test(NAME output.FolderOwnership COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_test.py
         ${PROJECT_BINARY_DIR}/Drivers ${CMAKE_CURRENT_BINARY_DIR}/output/folders)
# A full disk (a small tmpfs; needs root, else skipped): exit 1 with a message, the checkpoint readable.
add_test(NAME output.DiskFull COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.py
         $<TARGET_FILE:BladeSpreading> ${CMAKE_CURRENT_BINARY_DIR}/output/diskfull)
set_tests_properties(output.DiskFull PROPERTIES SKIP_RETURN_CODE 77)
# Seeded fuzzing of every driver's command line and config files: each malformed input exits 2.
add_test(NAME badinput.Fuzz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_options.py ${PROJECT_BINARY_DIR}/Drivers
         ${CMAKE_CURRENT_BINARY_DIR}/badinput/fuzz)
# The force hook (addExternalForces): drag to the terminal velocity, the budget's external work.
dpm_add_unit_test(ExternalForceTests ExternalForceTests.cpp)

# The calibration drivers (docs/calibration.md): the heap profile and flank fits, the bulk packing,
# surface height and Hausner ratio against hand-computed cases.
dpm_add_unit_test(CalibrationAnalysisTests CalibrationAnalysisTests.cpp)
target_link_libraries(CalibrationAnalysisTests PRIVATE dpm_analysis)
# The ApparentDensity cup's tap (drop and sine) against its closed forms.
dpm_add_unit_test(TapMotionTests TapMotionTests.cpp)
# AngleOfRepose on a tiny heap (0.5 mm plate, 0.17 mm slice, 0.01 mm^3 poured, Bo 4; about 2 s of
# CPU): the stored reference, and 1 and 2 threads bit-identical; the physics check: frictionless
# spheres heap at a few degrees, mu_s 0.5 / mu_r 0.4 at more than 20 (about 15 s of CPU).
set(DPM_HEAP_TINY --base-width 0.5e-3 --width 0.17e-3 --powder-volume 0.01e-9 --pour-rate 1e-9 --pour-height 0.45e-3
    --pour-width 0.15e-3 --settle-time-max 0.05 --rest-energy-ratio 1e-3 --bond-number 4)
dpm_add_selftest(AngleOfReposeTiny AngleOfRepose ${DPM_HEAP_TINY})
add_test(NAME reproducible.AngleOfRepose
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reproducibility.sh $<TARGET_FILE:AngleOfRepose>
                 ${CMAKE_CURRENT_BINARY_DIR}/reproducible/AngleOfRepose ${DPM_HEAP_TINY})
add_test(NAME calibration.AngleOfReposeRisesWithFriction
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calibration_physics_test.py $<TARGET_FILE:AngleOfRepose>
                 ${CMAKE_CURRENT_BINARY_DIR}/calibration/angle-of-repose)
# Drivers/Calibration/hausner_levels.py (the Hausner ratio of the mean level over the last taps,
# its scatter and drift) on a synthetic run folder with ratios known by hand, and its bad input.
add_test(NAME calibration.HausnerLevels
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hausner_levels_test.py
                 ${PROJECT_SOURCE_DIR}/Drivers/Calibration/hausner_levels.py ${CMAKE_CURRENT_BINARY_DIR}/calibration/hausner-levels)
# Drivers/Calibration/hausner_cup.ini (the deep cup of the Hausner table): every line read by the
# driver, the command line winning over it, the cup at least 30 D50 deep.
add_test(NAME calibration.HausnerCupConfig
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hausner_cup_config_test.py $<TARGET_FILE:ApparentDensity>
                 ${PROJECT_SOURCE_DIR}/Drivers/Calibration/hausner_cup.ini ${CMAKE_CURRENT_BINARY_DIR}/calibration/hausner-cup)
# ApparentDensity on a tiny cup (0.35 x 0.17 mm, 0.32 mm deep, Bo 4, 3 taps; about 7 s of CPU): the
# stored reference, and killed after a restart file and resumed (the blade's and the taps' motion
# are set again from the driver's state): bit-identical to the run never stopped.
set(DPM_CUP_TINY --cup-length 0.35e-3 --cup-height 0.32e-3 --width 0.17e-3 --powder-volume 0.013e-9 --pour-gap 0.1e-3
    --blade-speed 0.1 --settle-time-max 0.015 --taps 3 --bond-number 4)
dpm_add_selftest(ApparentDensityTiny ApparentDensity ${DPM_CUP_TINY})
add_test(NAME restart.ApparentDensityKilledAndResumed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh $<TARGET_FILE:ApparentDensity>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart/ApparentDensity ${DPM_CUP_TINY})
# The same cup with a collar (the rim brushed, the side walls raised after the strike) and drop
# taps of 0.2 mm, killed after its first restart file at t = 0.1 s, in its taps (they begin at
# about 0.06 s and end after 0.2 s): the side walls' collar and tap motion are set again.
add_test(NAME restart.ApparentDensityCollarKilledInTaps
         COMMAND ${CMAKE_COMMAND} -E env RESTART_INTERVAL=0.1 ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh
                 $<TARGET_FILE:ApparentDensity> ${CMAKE_CURRENT_BINARY_DIR}/restart/ApparentDensityCollar
                 --cup-length 0.35e-3 --cup-height 0.32e-3 --width 0.17e-3 --powder-volume 0.013e-9 --pour-gap 0.1e-3
                 --blade-speed 0.1 --settle-time-max 0.015 --bond-number 4
                 --taps 6 --tap-amplitude 0.2e-3 --tap-frequency 40 --collar-height 0.2e-3)
