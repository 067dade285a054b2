hribench_module(image DEPS hribench_core_util)
# Dense SIFT, dictionaries, spatial pyramids (chapter 3.1): VLFeat (vl/dsift.h, -lvl) in dsift.cpp,
# OpenCV features2d/ml in dsift_opencv*.cpp only; dictionaries use k-means from core/learn.
find_library(VLFEAT_LIB vl REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core features2d ml)
target_link_libraries(hribench_core_image PUBLIC hribench_core_learn PRIVATE ${VLFEAT_LIB} ${OpenCV_LIBS})
target_include_directories(hribench_core_image SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# ImageCLEF 2012/2013 loaders and writers (imageclef.cpp): JPEG/PNG codecs, PCD clouds via core/cloud.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
target_link_libraries(hribench_core_image PUBLIC hribench_core_cloud PRIVATE ${OpenCV_LIBS})
# Strict decoding (strict_decode.cpp): libjpeg with warnings as errors, PNG chunk CRCs via zlib.
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(hribench_core_image PRIVATE JPEG::JPEG ZLIB::ZLIB)
