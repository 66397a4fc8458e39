# detector: graph-constraint detection (seed 000, arrives with its issue) and
# sensor fusion (seed 001).
find_package(OpenCV 4 REQUIRED COMPONENTS features2d ml)
seeksim_library(seeksim_detector
  SOURCES
    fusion/levels.cc
    fusion/image_region.cc
    fusion/bayes_net.cc
    fusion/colour_sensor.cc
    fusion/background_model.cc
    fusion/shape_sensor.cc
    fusion/texture_sensor.cc
    fusion/fusion_detector.cc
  DEPS seeksim_sim opencv_features2d
  PRIVATE_DEPS opencv_ml opencv_imgcodecs)
