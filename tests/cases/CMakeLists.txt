# Case-level tests: the shipped cases and the applications run as a user runs them.

# OpenFOAM's own reader accepts every dictionary we ship.
file(GLOB openfoamBashrc /usr/share/openfoam/etc/bashrc /usr/lib/openfoam/openfoam*/etc/bashrc)
if(openfoamBashrc)
    list(GET openfoamBashrc 0 openfoamBashrc)
    add_test(NAME Dictionaries.openfoamReadsShippedDictionaries
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFoamDictionaries
                ${PROJECT_SOURCE_DIR} ${openfoamBashrc})
else()
    message(STATUS "OpenFOAM not found: shipped dictionaries are not checked with foamDictionary")
endif()

# The flagship tutorial runs as written and ParaView opens what it wrote.
find_program(SPH_PVPYTHON NAMES pvpython pvbatch)
if(SPH_PVPYTHON)
    add_test(NAME Tutorials.rotatingDiskSector40RunsAndOpensInParaView
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:particleSetup>
            ${CMAKE_CURRENT_BINARY_DIR}/tutorials rotatingDisk/sector40
            ${SPH_PVPYTHON} 4)
    # A few solver steps (the tutorial's own end time takes minutes); the
    # picture is rendered too.
    set_tests_properties(Tutorials.rotatingDiskSector40RunsAndOpensInParaView
        PROPERTIES TIMEOUT 600 ENVIRONMENT "SPH_END_TIME=1e-05;${SPH_TEST_ENVIRONMENT}")
endif()

add_test(NAME RunFunctions.behaveAsAllrunScriptsExpect
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkRunFunctions ${PROJECT_SOURCE_DIR})

# Installed as a package (cmake --install), a copy of a tutorial runs from
# the user's own folder with nothing but the installed etc/bashrc sourced:
# poiseuille's `Allrun -test`, the quickest tutorial variant.
add_test(NAME Install.tutorialCopyRunsWithInstalledBashrc
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runInstalled
        ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(Install.tutorialCopyRunsWithInstalledBashrc
    PROPERTIES TIMEOUT 300 ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

# Validation cases (each file registers the ctest cases of one tutorial).
# Each long one states its COST, about its run time in seconds, so that a
# fresh build's `ctest -j2`, which has no timings yet, starts the longest
# first instead of ending on one of them alone.
foreach(validation hydrostatic damBreak channels filmThinning surfaceTension)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${validation}.cmake OPTIONAL)
endforeach()
