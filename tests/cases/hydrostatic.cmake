# A water column settles and stays at rest (tutorials/hydrostatic): the
# tutorial's `Allrun -settle` on a fresh copy, a column 6 l0 wide, 12 l0 high
# and 3 l0 deep at water's viscosity, left for 10 s from the cubic lattice,
# then hydrostaticCheck -time 10: -check over the 2,000 steps to 10.5 s: the
# fluid's largest speed below 1 % of sqrt(g H), its density error below 1 %,
# the free surface flat within 0.5 l0. The lattice rearranges in the first
# second (speed 6.9 % of sqrt(g H) at 1 s) and that motion dies out slowly:
# 1.0 % at 5 s, 0.61 % at 8 s, 0.36 % at most over 10-10.5 s
# (tutorials/hydrostatic/README.md).
add_test(NAME Validation.hydrostaticColumnRestsAfterSettling
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runValidation
        ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
        ${CMAKE_CURRENT_BINARY_DIR}/validation hydrostatic -settle
        hydrostaticCheck -case settle -time 10: -check)
set_tests_properties(Validation.hydrostaticColumnRestsAfterSettling PROPERTIES TIMEOUT 600 COST 60
    ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")
