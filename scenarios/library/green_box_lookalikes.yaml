# The paper's conditions and one to three objects of the box's colour and size that are not the box: a plain
# green tin, a yellower box printed otherwise, a pack of green bottles. The fusion must tell the box from
# them; without the box a trial must end "absent", not FOUND on a look-alike.
kind: green_box
seed: 17
trials: 10
absent_rate: 0.3
lighting:
  luminosities: [0.6, 1.0, 1.4]
lookalikes:
  count: [1, 3]
arm:
  pose_error_mm: 2
  pose_error_deg: 0.2
