# The paper's goal keeper (section 6) against a standard shot suite at the blue goal.
# The keeper starts 0.45 m in front of the goal line, 1.05 m from the back wall (the Y_REF of
# examples/goalkeeper.yaml: its right-hand infrared pair 6/7 reads the back wall at about 0.82 m),
# heading along the line toward -y, so that its right side (infrared 6 and 7) faces the goal.
# Shots start 2, 3.5 and 5 m from the goal centre, 20 degrees left and right of the axis, at
# 2 to 5 m/s, aimed at five points across the mouth; all 30 are on target.
field: msl-2000
seconds: 160
seed: 1
cycle: 0.02
teams:
  - name: blue
    model: examples/goalkeeper.yaml
    controller: python
    robots:
      - pose: [-4.05, 0.0, -1.5707963267948966]
ball: {pos: [0.0, 0.0], vel: [0.0, 0.0]}
comm: {latency: 0.0, loss: 0.0}
noise: true
shots:
  goal: blue
  timeout: 4.0
  settle: 0.5
  list:
    - {from: [-2.621, -0.684], to: [-4.5, -0.8], speed: 2.0}
    - {from: [-2.621, -0.684], to: [-4.5, -0.4], speed: 2.75}
    - {from: [-2.621, -0.684], to: [-4.5, 0.0], speed: 3.5}
    - {from: [-2.621, -0.684], to: [-4.5, 0.4], speed: 4.25}
    - {from: [-2.621, -0.684], to: [-4.5, 0.8], speed: 5.0}
    - {from: [-2.621, 0.684], to: [-4.5, -0.8], speed: 3.5}
    - {from: [-2.621, 0.684], to: [-4.5, -0.4], speed: 4.25}
    - {from: [-2.621, 0.684], to: [-4.5, 0.0], speed: 5.0}
    - {from: [-2.621, 0.684], to: [-4.5, 0.4], speed: 2.0}
    - {from: [-2.621, 0.684], to: [-4.5, 0.8], speed: 2.75}
    - {from: [-1.211, -1.197], to: [-4.5, -0.8], speed: 5.0}
    - {from: [-1.211, -1.197], to: [-4.5, -0.4], speed: 2.0}
    - {from: [-1.211, -1.197], to: [-4.5, 0.0], speed: 2.75}
    - {from: [-1.211, -1.197], to: [-4.5, 0.4], speed: 3.5}
    - {from: [-1.211, -1.197], to: [-4.5, 0.8], speed: 4.25}
    - {from: [-1.211, 1.197], to: [-4.5, -0.8], speed: 2.75}
    - {from: [-1.211, 1.197], to: [-4.5, -0.4], speed: 3.5}
    - {from: [-1.211, 1.197], to: [-4.5, 0.0], speed: 4.25}
    - {from: [-1.211, 1.197], to: [-4.5, 0.4], speed: 5.0}
    - {from: [-1.211, 1.197], to: [-4.5, 0.8], speed: 2.0}
    - {from: [0.198, -1.71], to: [-4.5, -0.8], speed: 4.25}
    - {from: [0.198, -1.71], to: [-4.5, -0.4], speed: 5.0}
    - {from: [0.198, -1.71], to: [-4.5, 0.0], speed: 2.5}
    - {from: [0.198, -1.71], to: [-4.5, 0.4], speed: 2.75}
    - {from: [0.198, -1.71], to: [-4.5, 0.8], speed: 3.5}
    - {from: [0.198, 1.71], to: [-4.5, -0.8], speed: 2.5}
    - {from: [0.198, 1.71], to: [-4.5, -0.4], speed: 2.75}
    - {from: [0.198, 1.71], to: [-4.5, 0.0], speed: 3.5}
    - {from: [0.198, 1.71], to: [-4.5, 0.4], speed: 4.25}
    - {from: [0.198, 1.71], to: [-4.5, 0.8], speed: 5.0}
