# lib/sim: the Bullet world behind `simulate` (robot as btMultiBody, terrains, depth sensor,
# scenarios). Bullet stays in the .cpp files; public headers only forward-declare its types.
# The folder is shared: the btMultiBody builder (multibody_builder.*) also serves lib/robot's
# tests, so every .cpp here is globbed rather than listed by one owner.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(stride PRIVATE ${sim_sources})
# Heightmap PNGs through libpng, not OpenCV's imgcodecs (heightmap_image.cpp says why).
target_link_libraries(stride PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM yaml-cpp PkgConfig::PNG)
