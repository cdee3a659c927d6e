# bifurc::core — the foundations every target uses: errors and the always-on check macro
# (check.h), file reading and atomic writes (file_io.h), strict YAML (yaml_archive.h) and JSON
# (strict_json.h), poses (pose.h), image files (image_io.h), recorded sweeps (recorded_sweep.h),
# the counter-based random source (random.h), the lazy loader of optional libraries (lazy_library.h),
# commands from outside run without a shell in a process group with a timeout (command.h),
# work over indices on a few threads with the first failure in order thrown (parallel.h)
# and small shared helpers (small_helpers.h). Uses no other target of the project.
# Image files (image_io.cc): libpng, libdeflate (the direct grayscale PNG path), and libtiff,
# which is dlopen'ed by its soname on first use (its headers only at build time), so that it
# and its codecs do not load with every command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
bifurc_soname_of(TIFF::TIFF bifurc_tiff_soname)

add_library(bifurc_core
  check.cc
  file_io.cc
  strict_json.cc
  yaml_archive.cc
  pose.cc
  image_io.cc
  lazy_library.cc
  command.cc
  recorded_sweep.cc
)
add_library(bifurc::core ALIAS bifurc_core)
target_include_directories(bifurc_core PUBLIC ${PROJECT_SOURCE_DIR})
bifurc_fuzz_coverage(check.cc file_io.cc strict_json.cc yaml_archive.cc recorded_sweep.cc)
target_link_libraries(bifurc_core
  PUBLIC Eigen3::Eigen yaml-cpp opencv_core nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG PkgConfig::LIBDEFLATE Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(bifurc_core PRIVATE $<TARGET_PROPERTY:TIFF::TIFF,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(bifurc_core PRIVATE BIFURC_LIBTIFF_SONAME="${bifurc_tiff_soname}")
# The PNG row loops (unfiltering, 16-bit byte swaps) are written to auto-vectorise; -O2 does not.
set_source_files_properties(image_io.cc TARGET_DIRECTORY bifurc_core PROPERTIES COMPILE_OPTIONS "-O3")
bifurc_fuzz_coverage(image_io.cc)  # after the line above, which sets (not appends) its options
