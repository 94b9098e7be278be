# The torque tracker's Kp x Kd grid on the -0.5 rad rotation: where it
# converges, oscillates or lets the block fall.
name: torque_gains
scenario: ../paper/rotate_torque.yaml
set: ["duration_s=60"]
parameters:
  - key: control.tracker.kp_N_m_N
    values: [0.0, 0.002, 0.005, 0.02]
  - key: control.tracker.kd_N_m_s_N
    values: [0.0, 0.0005, 0.002]
