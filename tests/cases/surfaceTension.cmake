# Surface tension (surfaceTensionModel surfaceAttraction, the tutorials'
# setting).

# The calibration droplet (R = 10.5 l0, round start with the l = 2 flow)
# rings at Rayleigh's period within 5 % with the shipped coefficient: a
# change of the model, the corrector or the analysis that moves it fails
# here. It starts from the set-up displaced by up to 0.05 l0 (seed 1,
# -displaced): -2.05 % of Rayleigh's period, and -0.17 % when the pair
# force's product is rounded in another order. The exact lattice is no
# check: it rings at +0.09 % with the one rounding and shows no period at
# all with the other (docs/surfaceTension.md).
add_test(NAME Validation.oscillatingDropletRingsAtRayleighsPeriod
    COMMAND $<TARGET_FILE:calibrateSurfaceTension>
        -case ${PROJECT_SOURCE_DIR}/tutorials/oscillatingDroplet
        -measure -displaced -check 0.05)
set_tests_properties(Validation.oscillatingDropletRingsAtRayleighsPeriod
    PROPERTIES TIMEOUT 900 COST 110 ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

# The calibration generalises: with the shipped coefficient (calibrated on
# R1 = 10.45 l0), R2 = 1.5 R1 at l0 and R1 at l0/1.5 ring at Rayleigh's
# period within 5 % (runCalibrationGeneralisation, over 2 periods: -3.08 %
# and -2.72 %). Droplets of 16,368 particles: each runs alone on both cores
# (about 3 min; two of them side by side on one thread each took 12.5 min
# over 3 periods, sharing the memory bandwidth). The result does not depend
# on the thread count (-1.80 % at R2 over 3 periods on 1 and 2 threads).
foreach(generalisation "radius;RadiusOneAndAHalfTimesLarger" "spacing;SpacingOneAndAHalfTimesFiner")
    list(GET generalisation 0 which)
    list(GET generalisation 1 what)
    set(name Validation.calibratedSurfaceTensionHoldsAtA${what})
    add_test(NAME ${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCalibrationGeneralisation
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:calibrateSurfaceTension> ${which})
    set_tests_properties(${name} PROPERTIES TIMEOUT 2400 COST 600 PROCESSORS 2
        ENVIRONMENT "OMP_NUM_THREADS=2;GOMP_SPINCOUNT=10000")
endforeach()

# The jet breaks up into the fastest-growing mode's drops (runJetBreakup:
# tutorials/liquidJet as shipped to 25 ms, Allrun -check).
add_test(NAME Validation.liquidJetBreaksIntoTheFastestModesDrops
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runJetBreakup
        ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
        ${CMAKE_CURRENT_BINARY_DIR}/validation/surfaceTension)
set_tests_properties(Validation.liquidJetBreaksIntoTheFastestModesDrops PROPERTIES TIMEOUT 1800 COST 250
    ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

# -start shape reaches the droplet set-up (the stretched ellipsoid at rest).
add_test(NAME SurfaceTension.calibrateSurfaceTensionStartsFromTheShapeAsked
    COMMAND $<TARGET_FILE:calibrateSurfaceTension>
        -case ${PROJECT_SOURCE_DIR}/tutorials/oscillatingDroplet
        -measure -start shape -radius 4 -periods 1.5)
set_tests_properties(SurfaceTension.calibrateSurfaceTensionStartsFromTheShapeAsked PROPERTIES
    PASS_REGULAR_EXPRESSION "\\(start: shape\\)" TIMEOUT 120
    ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

# tutorials/sessileDrop runs as a user runs it, shortened to 4 ms (the
# physics of the drop on the wall is asserted by the SurfaceTension.drop*
# tests), and ParaView opens what it wrote when it is installed.
set(sessileDropViewer "")
if(SPH_PVPYTHON)
    set(sessileDropViewer ${SPH_PVPYTHON})
endif()
add_test(NAME Tutorials.sessileDropRunsAndOpensInParaView
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runSessileDrop
        ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
        ${CMAKE_CURRENT_BINARY_DIR}/tutorials/sessileDropCase ${sessileDropViewer})
set_tests_properties(Tutorials.sessileDropRunsAndOpensInParaView PROPERTIES TIMEOUT 300
    ENVIRONMENT "SPH_END_TIME=0.004;${SPH_TEST_ENVIRONMENT}")

# Each utility as a function object during the solve writes the tables it
# writes from the written times (runFunctionObjectDuringTheSolve: its
# tutorial for a few written times, about 2 s each).
foreach(utility dropletOscillation jetBreakup sessileDrop)
    set(name SurfaceTension.${utility}DuringTheSolveWritesWhatItWritesFromTheWrittenTimes)
    add_test(NAME ${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runFunctionObjectDuringTheSolve
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
            ${CMAKE_CURRENT_BINARY_DIR}/functionObjects/${utility} ${utility})
    set_tests_properties(${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")
endforeach()
