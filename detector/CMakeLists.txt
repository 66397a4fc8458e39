# detector: graph-constraint detection (seed 000) and sensor fusion (seed 001).
find_package(OpenCV 4 REQUIRED COMPONENTS calib3d features2d ml rgbd)
find_package(PCL 1.12 REQUIRED COMPONENTS common features segmentation)
seeksim_library(seeksim_detector
  SOURCES
    fusion/levels.cc
    fusion/image_region.cc
    fusion/bayes_net.cc
    fusion/sensor_order.cc
    fusion/colour_sensor.cc
    fusion/gaussian_mixture.cc
    fusion/colour_table.cc
    fusion/background_model.cc
    fusion/box_pose_fit.cc
    fusion/shape_sensor.cc
    fusion/texture_sensor.cc
    fusion/fusion_model.cc
    fusion/detector_profile.cc
    fusion/seeksim_sensors.cc
    fusion/paper_sensors.cc
    fusion/fusion_detector.cc
    fusion/paper_colour.cc
    fusion/paper_background.cc
    fusion/paper_candidates.cc
    fusion/paper_shape.cc
    fusion/paper_texture.cc
    graph/plane_segmentation.cc
    graph/cell_planes.cc
    graph/scene_graph.cc
    graph/constraint_factory.cc
    graph/constraint_size.cc
    graph/constraint_orientation.cc
    graph/constraint_location.cc
    graph/constraint_pairwise_vertical.cc
    graph/constraint_convex_box.cc
    graph/constraint_rectangle.cc
    graph/has_handle.cc
    graph/hand_shape.cc
    graph/constraint_hand_arm.cc
    graph/pointing_detection.cc
    graph/pointing_tracker.cc
    graph/tabletop_objects.cc
    graph/up_direction.cc
    graph/kitchen_perception.cc
    graph/target_describer.cc
    graph/target_detector.cc
    graph/template_graph.cc
    graph/matcher.cc
    graph/drawer_detection.cc
    graph/check_order.cc
  DEPS seeksim_sim opencv_features2d opencv_calib3d yaml-cpp
  PRIVATE_DEPS opencv_ml opencv_imgcodecs opencv_rgbd ${PCL_FEATURES_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES})
target_compile_definitions(seeksim_detector PUBLIC SEEKSIM_TEMPLATES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/graph/templates")
