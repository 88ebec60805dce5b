add_executable(sphFoam sphFoam/sphFoam.cpp)
target_link_libraries(sphFoam PRIVATE sphPhysics sphFunctionObjects)
