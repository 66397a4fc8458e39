# scenarios/datasets: BOP datasets: the frame sources, the writer and reader, generation, worker processes, progress.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_datasets
  SOURCES
    bop_annotation.cc
    bop_check.cc
    model_projection.cc
    bop_dataset.cc
    bop_models.cc
    ply_header.cc
    bop_reader.cc
    camera_files.cc
    dataset_generation.cc
    frame_file.cc
    pcd_frame.cc
    frame_source.cc
    object_catalogue.cc
    progress_bar.cc
    worker_processes.cc
  DEPS seeksim_setup)
