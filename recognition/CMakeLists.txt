# recognition: the recognizer's converter module (MMM → features), banded DTW with LB_Keogh,
# nearest-neighbour and barycentre models, training, online segmentation, evaluation.
add_library(mmmsim_recognition
  src/features.cpp
  src/mmm_mirror.cpp
  src/dtw.cpp
  src/model.cpp
  src/train.cpp
  src/recognizer.cpp
  src/labelled_set.cpp
  src/evaluation.cpp)
target_include_directories(mmmsim_recognition PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_recognition
  PUBLIC mmmsim_core mmmsim_motion_io nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE mmmsim_models mmmsim_retarget opencv_core opencv_imgproc opencv_imgcodecs)
