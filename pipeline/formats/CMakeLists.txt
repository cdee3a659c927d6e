# bifurc::formats — the field's file formats (docs/file-formats.md): PLUS sequence files
# (MetaImage 2D+t with per-frame transforms), 3D Slicer volume sequences (.seq.nrrd) and
# markups (.mrk.json), and the nnU-Net / MONAI data-set layouts. Uses bifurc::core (errors,
# recorded sweeps, poses, PNG), bifurc::method (pose interpolation) and bifurc::calibration
# (a sweep's calibration file, the image-plane model, N-wire patterns). PLUS's XML files (device
# sets, calibration results) are read through Expat (Debian's libexpat1-dev). The containers go through ITK's MetaIO and NrrdIO only
# (libITKMetaIO, libITKNrrdIO: two small libraries of Debian's libinsighttoolkit5-dev that
# need nothing of ITK but zlib; not ITK's CMake package, which would drag in all of ITK's
# modules), kept PRIVATE to this target behind containers.h.
find_package(ZLIB REQUIRED)
find_package(EXPAT REQUIRED)  # PLUS's XML files (xml_document.cc; Debian's libexpat1-dev)
find_path(BIFURC_ITK_INCLUDE_DIR NAMES metaImage.h NrrdIO.h PATH_SUFFIXES ITK-5.2 ITK-5.3 ITK-5.1 REQUIRED)
find_library(BIFURC_ITK_METAIO NAMES ITKMetaIO-5.2 ITKMetaIO-5.3 ITKMetaIO-5.1 libITKMetaIO-5.2.so.1 REQUIRED)
find_library(BIFURC_ITK_NRRDIO NAMES ITKNrrdIO-5.2 ITKNrrdIO-5.3 ITKNrrdIO-5.1 libITKNrrdIO-5.2.so.1 REQUIRED)

add_library(bifurc_formats
  containers.cc
  plus_sequence.cc
  slicer_sequence.cc
  markups.cc
  sequence_input.cc
  dataset_layouts.cc
  transform_repository.cc
  xml_document.cc
  plus_device_set.cc
)
add_library(bifurc::formats ALIAS bifurc_formats)
target_include_directories(bifurc_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(bifurc_formats SYSTEM PRIVATE ${BIFURC_ITK_INCLUDE_DIR})
target_link_libraries(bifurc_formats PUBLIC bifurc::core bifurc::method bifurc::calibration opencv_core PRIVATE opencv_imgproc ZLIB::ZLIB EXPAT::EXPAT
  ${BIFURC_ITK_METAIO} ${BIFURC_ITK_NRRDIO})
# containers.cc includes the ITK headers; compiled alone so their macros stay out of the batch.
set_source_files_properties(containers.cc TARGET_DIRECTORY bifurc_formats PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
bifurc_fuzz_coverage(containers.cc plus_sequence.cc slicer_sequence.cc transform_repository.cc xml_document.cc plus_device_set.cc)
