# scenarios/interaction: the pointing interaction session (seed 000 VII): world, view, session.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_interaction
  SOURCES
    interaction_experiment.cc
    interaction_session.cc
    interaction_report.cc
    interaction_view.cc
    interaction_world.cc
  DEPS seeksim_report)
