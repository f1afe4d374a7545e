# Vision + force with the camera centre on the plane P̂ moves in (table top + marker radius):
# the task is degenerate (paper §5) and must be reported as such.
version: 1
name: servo_degenerate
law: vision_force
camera:
  center: [1.4, -0.8, -0.142]
  look_at: [0.6, -0.15, -0.142]
  up: [0, 0, 1]
  focal_length: 0.008
  sensor: [0.0064, 0.0048]
  pixels: [640, 480]
motion: {starts: 1}
