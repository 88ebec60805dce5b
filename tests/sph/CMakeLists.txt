file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# DropletOscillationTest runs the calibration droplet (sphCalibration, set up
# by sphSetup).
sph_add_gtest(sphTests SOURCES ${sources} LIBS sphPhysics sphPost sphCalibration sphSetup)
# ValidationFunctionObjectsTest runs sphFoam and the validation utilities.
add_dependencies(sphTests sphFoam surgeFront channelProfile hydrostaticCheck)
