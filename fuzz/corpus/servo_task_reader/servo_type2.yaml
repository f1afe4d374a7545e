# Type II motion (paper §3): P̂ moves 10 cm toward the camera along one generating line of
# the block edge's visual constraint surface, its image held where it started on the edge's
# image, with the wrong arm and camera model. docs/SERVO_TASKS.md describes the keys.
version: 1
name: servo_type2
law: type2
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
  on_surface: {tau: 0.5, standoff: 0.2}
motion: {speed: 0.05, travel: 0.1}
model_error: {seed: 2}
servo: {rate: 1000, camera_rate: 30, latency_frames: 1, gain: 10, duration: 4}
compare_without_correction: true
