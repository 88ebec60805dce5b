# `cmake --install build --prefix P` lays P out as the source tree is laid
# out for a user, so etc/bashrc and the tutorials' Allrun scripts work the
# same from either:
#     P/bin          the applications (what the build puts in build/bin)
#     P/etc          bashrc, RunFunctions, installDependencies, dependencies
#     P/tutorials    the cases, cleaned (each one's Allclean)
#     P/docs         the documentation, with P/README.md
# A tree of its own, as OpenFOAM's: by default /opt/sphFoam-<version>, not
# spread over /usr/local (whose etc/ and bin/ hold other programs').
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
    set(CMAKE_INSTALL_PREFIX /opt/sphFoam-${PROJECT_VERSION}
        CACHE PATH "Install folder: P/etc/bashrc sets up sphFoam from it" FORCE)
endif()

# The applications are the executables defined under applications/.
function(sph_collect_executables dir result)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    set(found)
    foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "EXECUTABLE")
            list(APPEND found ${target})
        endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(subdir IN LISTS subdirs)
        sph_collect_executables(${subdir} subFound)
        list(APPEND found ${subFound})
    endforeach()
    set(${result} ${found} PARENT_SCOPE)
endfunction()

sph_collect_executables(${PROJECT_SOURCE_DIR}/applications sphApplications)
# Installed binaries keep the link path of libraries outside the system's
# folders (VTK, Boost), which CMake otherwise drops at install.
set_target_properties(${sphApplications} PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS ${sphApplications} RUNTIME DESTINATION bin)
# The VTK writer that the applications load on their first VTK file.
install(TARGETS sphVtpWriter LIBRARY DESTINATION lib)

install(FILES etc/bashrc etc/RunFunctions etc/dependencies DESTINATION etc)
install(PROGRAMS etc/installDependencies DESTINATION etc)
install(FILES README.md DESTINATION .)
install(DIRECTORY docs/ DESTINATION docs)
install(DIRECTORY tutorials/ DESTINATION tutorials USE_SOURCE_PERMISSIONS)

# A source tree that has run its tutorials holds their results: the
# installed cases start from their dictionaries only.
install(CODE [[
    set(sphPrefix "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")
    set(ENV{SPH_PROJECT_DIR} "${sphPrefix}")
    file(GLOB sphAllcleans "${sphPrefix}/tutorials/*/Allclean")
    foreach(allclean IN LISTS sphAllcleans)
        execute_process(COMMAND "${allclean}" RESULT_VARIABLE status OUTPUT_QUIET)
        if(NOT status EQUAL 0)
            message(FATAL_ERROR "${allclean} failed (${status}): the installed case is not clean")
        endif()
    endforeach()
]])
