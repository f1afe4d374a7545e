# Type I motion (paper §3): P̂ moves along the visual constraint surface of the block's
# front top edge, its image kept on the edge's image, with a controller whose arm model is
# 2 % / 1° wrong and whose camera is 1 cm / 1° off. docs/SERVO_TASKS.md describes the keys.
version: 1
name: servo_type1
law: type1
camera:
  center: [1.3, -0.7, 0.45]
  look_at: [0.65, -0.15, -0.05]
  up: [0, 0, 1]
  focal_length: 0.008
  sensor: [0.0064, 0.0048]
  pixels: [640, 480]
tool: {point: [0, 0, 0.1], marker_radius: 0.008}
feature: block_px
start:
  on_surface: {tau: 0.1, standoff: 0.25}
motion: {speed: 0.05, tau_end: 0.9}
model_error: {seed: 5, link_length_fraction: 0.02, joint_offset_deg: 1, camera_position: 0.01,
              camera_angle_deg: 1}
servo: {rate: 1000, camera_rate: 30, latency_frames: 1, gain: 10, duration: 6}
compare_without_correction: true
