# Start-up Poiseuille and Couette flows (tutorials/poiseuille, tutorials/couette):
# each tutorial's `Allrun -test` on a fresh copy (to t = 0.5 s, five decay
# times L^2/(pi^2 nu): steady to 1 % of the peak), then channelProfile
# -latestTime -check, which fails when the velocity profile's L2 error
# exceeds 3 % of the peak velocity against the series solution of Morris,
# Fox & Zhu (1997). Without the extrapolated wall velocity the Poiseuille
# case gives 14 %, the Couette case 1.5 %.
foreach(channel poiseuille couette)
    add_test(NAME Validation.${channel}SteadyProfileWithin3Percent
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runValidation
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
            ${CMAKE_CURRENT_BINARY_DIR}/validation ${channel} -test
            channelProfile -case test -latestTime -check)
    set_tests_properties(Validation.${channel}SteadyProfileWithin3Percent
        PROPERTIES TIMEOUT 300 ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")
endforeach()
