version: 1
name: malformed
law: type1
feature: block_px
start:
  on_surface: {tau: 0.2, standoff: 0.25}
servo: {rate: 1000, camera_rate: thirty}
