# Surface tension (surfaceTensionModel surfaceAttraction, the tutorials'
# setting). The generalisation of the calibrated coefficient to other radii
# and spacings takes droplets of 16,000 particles: tests/benchmarks/
# surfaceTensionCalibration, not ctest.

# The calibration droplet started the other way (the round ball with the
# l = 2 flow instead of the stretched one at rest) rings at Rayleigh's
# period within 5 % with the coefficient calibrated on the stretched start.
add_test(NAME Validation.oscillatingDropletRingsAtRayleighsPeriodFromARoundStart
    COMMAND $<TARGET_FILE:calibrateSurfaceTension>
        -case ${PROJECT_SOURCE_DIR}/tutorials/oscillatingDroplet
        -measure -start velocity -check 0.05)
set_tests_properties(Validation.oscillatingDropletRingsAtRayleighsPeriodFromARoundStart
    PROPERTIES TIMEOUT 900)

# The jet breaks up into the fastest-growing mode's drops (runJetBreakup:
# tutorials/liquidJet as shipped, Allrun -check).
add_test(NAME Validation.liquidJetBreaksIntoTheFastestModesDrops
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runJetBreakup
        ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
        ${CMAKE_CURRENT_BINARY_DIR}/validation/surfaceTension)
set_tests_properties(Validation.liquidJetBreaksIntoTheFastestModesDrops PROPERTIES TIMEOUT 1800)
