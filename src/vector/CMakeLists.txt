# Vector figures (PDF, SVG, EPS) through Cairo, with exact hidden-line removal: the figure core
# only, like the GL renderer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(gyrophase_vector STATIC vector_writer.cpp hidden_lines.cpp latex_overlay.cpp)
target_include_directories(gyrophase_vector PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_vector
  PUBLIC gyrophase_figure
  PRIVATE PkgConfig::CAIRO Freetype::Freetype gyrophase_warnings)
