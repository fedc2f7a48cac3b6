# cac_cues: the two-cue conditioning experiment (the paper's §IV-B): the trial timeline, the
# input codes, the encoder and the experiment over many critics. No physics.
add_library(cac_cues
  cue_code.cpp
  cue_encoder.cpp
  two_cue.cpp
  two_cue_experiment.cpp
)
target_include_directories(cac_cues PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_cues PUBLIC cac_base cac_core PRIVATE Threads::Threads $<BUILD_INTERFACE:cac_warnings>)
