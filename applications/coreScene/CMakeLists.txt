# coreScene: the physics core alone (no OpenFOAM) on a box scene at a fixed
# time step, for the error-against-run-time study.
add_executable(coreScene coreScene.cpp)
target_link_libraries(coreScene PRIVATE hardSphere)
