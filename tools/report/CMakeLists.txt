# bifurc::report — what a run, suite or sweep writes for people: a run's result.json, summary and
# intermediates (run_report.h), its figures (run_figures.h, drawn by gnuplot), its frames in
# the field's sequence formats (run_formats.h), and report.html for the output folders of bifurc run, suite and sweep (report.h) with the viewer
# data a run writes for it (viewer_data.h). Uses bifurc::runner and bifurc::studies (runner.h,
# suite.h, sweep.h) and reads the files the commands write; the commands call it.
#
# The pages inline plotly.js's gl3d bundle (run pages: the 3D view) and its cartesian bundle
# (sweep pages: lines and heatmaps), npm packages pinned in package.json / package-lock.json and
# installed by tools/setup.sh (npm ci) into node_modules/, embedded here at build time with our
# own scripts and styles (assets/). Without them the build goes on and the pages say that the
# charts are missing (and the report tests fail).
set(bifurc_report_npm ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
set(bifurc_plotly_gl3d ${bifurc_report_npm}/plotly.js-gl3d-dist-min/plotly-gl3d.min.js)
set(bifurc_plotly_cartesian ${bifurc_report_npm}/plotly.js-cartesian-dist-min/plotly-cartesian.min.js)
# Configure again when npm ci has (re)installed them (tools/setup.sh writes .bifurc-installed; while
# it is missing, every build configures again and repeats the warning below).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  ${bifurc_report_npm}/.bifurc-installed)
if(EXISTS ${bifurc_plotly_gl3d} AND EXISTS ${bifurc_plotly_cartesian})
  set(bifurc_has_plotting ON)
  set(bifurc_plotting_files ${bifurc_plotly_gl3d} ${bifurc_plotly_cartesian})
else()
  set(bifurc_has_plotting OFF)
  set(bifurc_plotly_gl3d "-")
  set(bifurc_plotly_cartesian "-")
  set(bifurc_plotting_files)
  message(WARNING "plotly.js is not installed in ${bifurc_report_npm}: run tools/setup.sh (npm ci); "
                  "report pages will say that their charts are missing")
endif()

set(bifurc_report_assets
  report.css=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css
  common.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/common.js
  run.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/run.js
  suite.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/suite.js
  sweep.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/sweep.js
  plotly-gl3d.js=${bifurc_plotly_gl3d}
  plotly-cartesian.js=${bifurc_plotly_cartesian})
list(JOIN bifurc_report_assets "|" bifurc_report_assets_arg)
set(bifurc_report_own_assets)
foreach(a report.css common.js run.js suite.js sweep.js)
  list(APPEND bifurc_report_own_assets ${CMAKE_CURRENT_SOURCE_DIR}/assets/${a})
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
          "-DASSETS=${bifurc_report_assets_arg}" -DHAS_PLOTTING=${bifurc_has_plotting}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${bifurc_report_own_assets} ${bifurc_plotting_files}
  COMMENT "Embedding the report pages' scripts and styles"
  VERBATIM)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# libjpeg for the frame images, dlopen'ed by its soname on first use (jpeg_writer.h).
find_package(JPEG REQUIRED)
bifurc_soname_of(JPEG::JPEG bifurc_jpeg_soname)

add_library(bifurc_report
  run_report.cc
  run_figures.cc
  run_formats.cc
  report.cc
  run_page.cc
  suite_page.cc
  sweep_page.cc
  csv_table.cc
  viewer_data.cc
  needle_files.cc
  jpeg_writer.cc
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
add_library(bifurc::report ALIAS bifurc_report)
target_include_directories(bifurc_report PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(bifurc_report PRIVATE $<TARGET_PROPERTY:JPEG::JPEG,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(bifurc_report PRIVATE BIFURC_LIBJPEG_SONAME="${bifurc_jpeg_soname}")
target_link_libraries(bifurc_report PUBLIC bifurc::runner bifurc::studies nlohmann_json::nlohmann_json
  PRIVATE bifurc::formats opencv_imgproc ${CMAKE_DL_LIBS})
