# Surface tension (surfaceTensionModel surfaceAttraction, the tutorials'
# setting). The generalisation of the calibrated coefficient to other radii
# and spacings takes droplets of 16,000 particles: tests/benchmarks/
# surfaceTensionCalibration, not ctest.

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
