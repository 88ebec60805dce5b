# The film on the spinning disk thins as the inviscid estimate says
# (runFilmThinning: sector40 narrowed to 2 degrees, 8 ms, filmProfile -check).
add_test(NAME Validation.rotatingDiskFilmThinsAsTheInviscidEstimate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runFilmThinning
        ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup> ${CMAKE_CURRENT_BINARY_DIR}/validation)
set_tests_properties(Validation.rotatingDiskFilmThinsAsTheInviscidEstimate PROPERTIES TIMEOUT 600 COST 35
    ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")
