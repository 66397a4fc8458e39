# Frames for the microwave template (detector/graph/templates/microwave.yaml): the kitchen's microwave
# moved along its shelf board and turned a little, its door towards the robot; frames without it
# show the bare shelf. Format: scenarios/experiments/target_scene_file.h.
target: microwave
scene: baxter_pointing
instances: [microwave]
place: {x: [1.56, 1.66], y: [-0.72, -0.42], yaw_deg: [-20, 20]}
look: [-0.17, 0, 0.14]
