# The manipulated object on the ground: the report's box (thesis ch. 6 and
# original-setup.md), or a cylinder or a mesh (docs/shapes.md).
block:
  shape: box                  # box | cylinder (inscribed in size_m along cylinder_axis) | mesh (mesh_file)
  size_m: [0.30, 0.30, 0.50]  # x (pulling direction), y (depth), z (height)
  mass_kg: 0.1
  ground_mu: 0.5              # effective block-ground friction coefficient
  x_m: 0.0                    # initial x of the block's centre
  y_m: 0.0                    # initial y of the block's centre
  yaw_rad: 0.0                # initial heading about world +z
  z_m: 0.0                    # initial height of the resting bottom edge (0: on the ground)
  angle_rad: 0.0              # initial tilt about the body y axis, resting on the bottom edge it tips onto
  angle_y_rad: 0.0            # initial tilt about the body -x axis (control.tilt_axis y's tilt: negative tips the top toward -y)
  damping_1_s: 0.0            # drag on the block, linear and angular (0: none)
  body: auto                  # auto | multibody (isotropic ground friction) | rigid (docs/control.md, ground friction)
  cylinder_axis: z            # shape cylinder: z stands it on its base, x or y lays it on its side
  cylinder_sides: 64          # shape cylinder: faces of the prism the controller plans on
  mesh_file: ""               # shape mesh: the file (OBJ, STL, PLY...), relative to the file that names it
  mesh_scale: 1.0             # shape mesh: the file's coordinates times this are metres
  inertia_kg_m2: [0.0, 0.0, 0.0]  # about the centre of mass, body x, y, z; zero: from the shape and mass
