# Image-hash regression tests. test_regress: hashes, comparisons, manifests, environment keys,
# the check driver and the hash/check commands, with synthetic figures drawn here.
# test_regress_chromium (ctest label "chromium", run alone with `ctest -L chromium`): opens an
# HTML report in headless Chromium (Debian package chromium) and validates it with xmllint
# (libxml2-utils).
set(regress_test_support synthetic_images.cpp png_variants.cpp)
gyrophase_add_test(test_regress
  SOURCES pixel_hash_test.cpp perceptual_hash_test.cpp image_comparison_test.cpp
          environment_key_test.cpp manifest_test.cpp manifest_paths_test.cpp check_test.cpp
          cli_test.cpp pdf_raster_test.cpp html_report_test.cpp
          ${regress_test_support}
  LIBS gyrophase_regress PNG::PNG Freetype::Freetype)
target_compile_definitions(test_regress PRIVATE GYROPHASE_BINARY="$<TARGET_FILE:gyrophase>")
add_dependencies(test_regress gyrophase)

add_executable(test_regress_chromium report_chromium_test.cpp ${regress_test_support})
target_link_libraries(test_regress_chromium PRIVATE gyrophase_regress PNG::PNG Freetype::Freetype
                      GTest::gtest GTest::gtest_main gyrophase_warnings)
gtest_discover_tests(test_regress_chromium DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS chromium TIMEOUT 180)

# gyrophase's own golden sets, rendered by `gyrophase check` with the real renderer (label
# golden; reports in the build tree): renderer.toml (the demo figure, a smoke test of the
# rendering environment), figures.toml (portraits, spin-up figure, animation frames) and
# vector.toml (the same figures as PDF, rasterised by poppler; its environment key adds the
# Cairo and poppler versions, so an upgrade of either leaves the PNG baselines alone).
foreach(set renderer figures vector)
  add_test(NAME golden_${set}
           COMMAND gyrophase check ${CMAKE_CURRENT_SOURCE_DIR}/golden/${set}.toml
                   --report ${CMAKE_CURRENT_BINARY_DIR}/golden-report/${set})
  set_tests_properties(golden_${set} PROPERTIES LABELS golden TIMEOUT 600)
endforeach()
