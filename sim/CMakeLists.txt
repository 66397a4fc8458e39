# sim: MuJoCo world, headless renderer, RGB-D frames and clouds, sensor noise, arms, ground truth;
# the readers of human-edited YAML fields every loader shares.
seeksim_library(seeksim_sim
  SOURCES
    world.cc
    gl_context.cc
    renderer.cc
    framebuffers.cc
    camera_model.cc
    rgbd_frame.cc
    sensor_noise.cc
    sensor_noise_options.cc
    colour_camera.cc
    lens_distortion.cc
    arm.cc
    ground_truth.cc
    rigid_links.cc
    link_mesh.cc
    point_cloud.cc
    pcd_file.cc
    frame_io.cc
    files.cc
    image_file.cc
    yaml_fields.cc
    option_schema.cc
    option_schema_json.cc
    json_fields.cc
    fault_injection.cc
    write_queue.cc
    video_file.cc
  DEPS mujoco::mujoco Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE_DEPS ${CMAKE_DL_LIBS} opencv_imgcodecs TBB::tbb ZLIB::ZLIB
    ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
# PCL headers are only needed by the cloud translation units (point_cloud.cc, pcd_file.cc, frame_io.cc).
target_include_directories(seeksim_sim SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(seeksim_sim PUBLIC SEEKSIM_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")

# OpenCV's video writer in a plugin that sim::VideoFile loads on first use (video_file.h): linked
# into the executable, videoio's 243 shared libraries cost every process about 0.3 s at start.
add_library(seeksim_video MODULE video_plugin.cc)
target_compile_options(seeksim_video PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(seeksim_video PRIVATE opencv_core opencv_videoio)
add_dependencies(seeksim_sim seeksim_video)
target_compile_definitions(seeksim_sim PRIVATE SEEKSIM_VIDEO_PLUGIN="$<TARGET_FILE:seeksim_video>")
