# Off-screen OpenGL renderer of figure descriptions. The backends load libOSMesa and libEGL at
# run time (dlopen): only their headers are needed to build, and one binary carries both.
add_library(gyrophase_render STATIC
  context.cpp osmesa_context.cpp egl_context.cpp gl_api.cpp gl_resources.cpp glyph_atlas.cpp
  target_geometry.cpp render_budget.cpp framebuffers.cpp static_layer_cache.cpp readback.cpp
  item_painter.cpp renderer.cpp renderer_in_background.cpp huge_pages.cpp)
target_include_directories(gyrophase_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(gyrophase_render SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMesa,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(gyrophase_render
  PUBLIC gyrophase_figure
  PRIVATE Freetype::Freetype ${CMAKE_DL_LIBS} gyrophase_warnings)
file(GLOB shader_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*.glsl")
gyrophase_embed(gyrophase_render NAMESPACE gyrophase_shaders FILES ${shader_files})
