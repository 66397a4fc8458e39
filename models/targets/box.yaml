# Frames for the box template (detector/graph/templates/box.yaml): the drawer room's cardboard box or
# its red crate, one per frame, moved and turned on the floor in front of the Baxter; the drawer
# cabinet (a box-shaped piece of furniture) is taken out. The waste bin and the stool stay as
# clutter. Format: scenarios/experiments/target_scene_file.h.
target: box
scene: baxter_drawer
instances: [drawer_room_clutter_0, drawer_room_clutter_2]
remove: [drawer_cabinet]
place: {x: [0.95, 1.3], y: [-0.3, 0.3], yaw_deg: [-180, 180]}
look: [0, 0, 0.1]
