# Goal-driven vision + force (paper §5): P̂'s tool tip pressed on the table at 2 N while the
# image distance to the goal mark's image shrinks, from random starts 3–12 cm from the goal
# with nominal velocities in random directions (some pointing away from the goal), with the
# wrong arm and camera model (a different one per start).
version: 1
name: servo_vision_force
law: vision_force
camera:
  center: [1.3, -0.7, 0.45]
  look_at: [0.65, -0.15, -0.05]
  up: [0, 0, 1]
  focal_length: 0.008
  sensor: [0.0064, 0.0048]
  pixels: [640, 480]
motion:
  nominal_speed: 0.03
  starts: 50
  start_radius: [0.03, 0.12]
  seed: 1
  desired_force: 2.0
  converged_px: 0.3
  tolerance: 0.0015
model_error: {seed: 1}
servo: {rate: 1000, camera_rate: 30, latency_frames: 1, gain: 10, duration: 4}
