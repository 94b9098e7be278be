# The peers' scene of issue 10 (docs/benchmarks.md): the block tipped by two
# 20-link tethers whose far ends move, tether-ground contact on, 60 s.
# Tether 1 runs from the block's top-left corner to a ground anchor on the
# left with 0.5 % slack (0.7419 m over a 0.73821 m span), its anchor moving
# +x at 5 mm/s; tether 2 lies straight and taut on the ground from the
# bottom-right of the block to +x, its anchor moving +x at 10 mm/s.
# Anchors and the ground-side attachment sit one link radius above the ground.
name: peer_scene
duration_s: 60.0
tether:
  links: 20
  mass_kg: 0.01            # 0.5 g links
  radius_m: 0.005
  collide_with_ground: true
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: path, path: [[0, -0.6976563352803776, 0, 0.005], [60, -0.3976563352803776, 0, 0.005]]}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.245]
    end: {type: path, path: [[0, 0.7027, 0, 0.005], [60, 1.3027, 0, 0.005]]}
