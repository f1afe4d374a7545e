# Visual guarded stop (paper §4): P̂ moves down at 4 cm/s from 3 cm above the visual
# constraint surface of the block's front top edge and stops when its image crosses the
# edge's image; the crossing is localised between frames with the joints at exposure.
version: 1
name: servo_guarded_stop
law: guarded_stop
camera:
  center: [1.3, -0.7, 0.45]
  look_at: [0.65, -0.15, -0.05]
  up: [0, 0, 1]
  focal_length: 0.008
  sensor: [0.0064, 0.0048]
  pixels: [640, 480]
feature: block_px
start:
  on_surface: {tau: 0.5, standoff: 0.25, shift: [0, 0, 0.03]}
motion: {velocity: [0, 0, -0.04]}
model_error: {seed: 3}
servo: {rate: 1000, camera_rate: 30, latency_frames: 1, duration: 3}
