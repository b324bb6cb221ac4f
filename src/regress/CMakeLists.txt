# Image-hash regression testing: pixel and perceptual hashes, comparisons and diff images,
# golden-set manifests keyed by rendering environment, HTML reports, the check driver.
file(GLOB regress_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(gyrophase_regress STATIC ${regress_sources})
target_include_directories(gyrophase_regress PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_regress
  PUBLIC gyrophase_io
  PRIVATE gyrophase_render gyrophase_pipeline gyrophase_vector
  PRIVATE Freetype::Freetype gyrophase_warnings)
