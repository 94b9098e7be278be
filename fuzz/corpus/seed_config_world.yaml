# The world every scenario starts from. Units are SI throughout.
gravity_m_s2: 9.81      # magnitude of gravity, along world -z
ground:
  enabled: true         # an infinite plane at z = 0
