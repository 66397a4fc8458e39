# The object catalogue of every seeksim scene: one BOP obj_id per rigid object, the same in every
# dataset `seeksim generate` writes (scenarios/datasets/object_catalogue.h). An object is a rigid
# link: a body and the bodies welded to it, so the pointing forearm, its hand and its index finger
# are three objects. The same body at another uniform scale of its geometry is another object (the
# drawer cabinet is drawn at seven). Ids are never renumbered or reused: add new objects at the end.
#   body:  the link's first body
#   scale: of its geometry (default 1)
# Bodies of robots are not annotated. A top-level body of a scene in neither list is an error.
robots: [baxter, st12]
objects:
  - {id: 1, body: green_box}
  - {id: 2, body: lookalike_tin}
  - {id: 3, body: lookalike_printed_box}
  - {id: 4, body: lookalike_bottle_pack}
  - {id: 5, body: occluder}
  - {id: 6, body: clutter_0}
  - {id: 7, body: clutter_1}
  - {id: 8, body: clutter_2}
  - {id: 9, body: clutter_3}
  - {id: 10, body: clutter_4}
  - {id: 11, body: drawer_cabinet, scale: 0.85}
  - {id: 12, body: drawer_cabinet, scale: 0.90}
  - {id: 13, body: drawer_cabinet, scale: 0.95}
  - {id: 14, body: drawer_cabinet, scale: 1.00}
  - {id: 15, body: drawer_cabinet, scale: 1.05}
  - {id: 16, body: drawer_cabinet, scale: 1.10}
  - {id: 17, body: drawer_cabinet, scale: 1.15}
  - {id: 18, body: drawer_room_clutter_0}
  - {id: 19, body: drawer_room_clutter_1}
  - {id: 20, body: drawer_room_clutter_2}
  - {id: 21, body: drawer_room_clutter_3}
  - {id: 22, body: table}
  - {id: 23, body: shelf}
  - {id: 24, body: microwave}
  - {id: 25, body: fridge}
  - {id: 26, body: mug}
  - {id: 27, body: bowl}
  - {id: 28, body: bottle}
  - {id: 29, body: hand_arm}
  - {id: 30, body: hand}
  - {id: 31, body: hand_index}
  - {id: 32, body: lookalike_ball}
  - {id: 33, body: lookalike_mat}
  - {id: 34, body: lookalike_mug}
