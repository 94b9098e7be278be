# The velocity tracker's step gain K (both robots) against settle time, for
# the thesis's -0.5 rad rotation.
name: velocity_gain
scenario: ../paper/rotate_velocity.yaml
set: ["duration_s=60"]
parameters:
  - zip:
      - key: robots.0.tracker.step_gain_m_N
        range: {start: 0.005, stop: 0.1, count: 6, scale: log}
      - key: robots.1.tracker.step_gain_m_N
        range: {start: 0.0125, stop: 0.25, count: 6, scale: log}
