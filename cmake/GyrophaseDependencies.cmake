# Every dependency is a Debian 12 package; scripts/setup.sh installs them all.
# A missing one stops configuration with the package that provides it.

macro(gyrophase_require found_var what package)
  if(NOT ${found_var})
    message(FATAL_ERROR "gyrophase needs ${what}: install the Debian package '${package}' "
                        "(or run scripts/setup.sh, which installs everything).")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
gyrophase_require(Eigen3_FOUND "Eigen 3.4" libeigen3-dev)

find_package(GMP QUIET)
find_package(CGAL 5.5 QUIET)
gyrophase_require(CGAL_FOUND "CGAL 5.5" libcgal-dev)
find_package(MPFI QUIET)
gyrophase_require(MPFI_FOUND "MPFI (for CGAL's Algebraic_kernel_d_1)" libmpfi-dev)

find_package(SUNDIALS 6.4 QUIET)
gyrophase_require(SUNDIALS_FOUND "SUNDIALS 6.4 (CVODE)" libsundials-dev)

find_package(PNG 1.6 QUIET)
gyrophase_require(PNG_FOUND "libpng 1.6" libpng-dev)

find_package(tomlplusplus 3 QUIET)
gyrophase_require(tomlplusplus_FOUND "toml++ 3" libtomlplusplus-dev)
find_package(CLI11 2 QUIET)
gyrophase_require(CLI11_FOUND "CLI11 2" libcli11-dev)
find_package(nlohmann_json 3.10 QUIET)
gyrophase_require(nlohmann_json_FOUND "nlohmann-json 3" nlohmann-json3-dev)

find_package(PkgConfig QUIET)
gyrophase_require(PKG_CONFIG_FOUND "pkg-config" pkg-config)
pkg_check_modules(OSMesa QUIET IMPORTED_TARGET osmesa)
gyrophase_require(OSMesa_FOUND "OSMesa" libosmesa6-dev)
pkg_check_modules(EGL QUIET IMPORTED_TARGET egl)
gyrophase_require(EGL_FOUND "EGL" libegl-dev)
find_package(Freetype 2.12 QUIET)
gyrophase_require(Freetype_FOUND "FreeType 2" libfreetype-dev)

if(GYROPHASE_BUILD_TESTS)
  find_package(GTest 1.12 QUIET)
  gyrophase_require(GTest_FOUND "GoogleTest" libgtest-dev)
  include(GoogleTest)
endif()
if(GYROPHASE_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 QUIET)
  gyrophase_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()

# CGAL's certified root isolation (Algebraic_kernel_d_1) needs MPFI, GMP and MPFR.
add_library(gyrophase_cgal INTERFACE)
target_link_libraries(gyrophase_cgal INTERFACE CGAL::CGAL ${MPFI_LIBRARIES})
target_include_directories(gyrophase_cgal SYSTEM INTERFACE ${MPFI_INCLUDE_DIR})
target_compile_definitions(gyrophase_cgal INTERFACE CGAL_USE_MPFI)

# Video (animations): FFmpeg's libavcodec/libavformat/libavfilter/libswscale.
pkg_check_modules(FFmpeg QUIET IMPORTED_TARGET libavcodec libavformat libavfilter libavutil libswscale)
gyrophase_require(FFmpeg_FOUND "FFmpeg's libraries"
                  "libavcodec-dev libavformat-dev libavfilter-dev libavutil-dev libswscale-dev")

# SHA-256 of canonical pixels (image-hash regression testing).
find_package(OpenSSL 3 QUIET)
gyrophase_require(OpenSSL_FOUND "OpenSSL 3 (libcrypto)" libssl-dev)
find_package(Threads REQUIRED)
