# A match: two teams of four (a goal keeper and three field players each) on the 2000 field.
# Blue defends the goal at x = -4.5, yellow the one at x = +4.5; the ball starts at the centre.
field: msl-2000
seconds: 120
seed: 7
cycle: 0.02
teams:
  - name: blue
    model: examples/goalkeeper.yaml
    controller: python
    robots:
      - pose: [-4.05, 0.0, -1.5707963267948966]
      - {pose: [-2.5, 1.2, 0.0], model: examples/field_player.yaml}
      - {pose: [-2.5, -1.2, 0.0], model: examples/field_player.yaml}
      - {pose: [-1.0, 0.0, 0.0], model: examples/field_player.yaml}
  - name: yellow
    model: examples/goalkeeper.yaml
    controller: python
    robots:
      - pose: [4.05, 0.0, 1.5707963267948966]
      - {pose: [2.5, -1.2, 3.141592653589793], model: examples/field_player.yaml}
      - {pose: [2.5, 1.2, 3.141592653589793], model: examples/field_player.yaml}
      - {pose: [1.0, 0.0, 3.141592653589793], model: examples/field_player.yaml}
ball: {pos: [0.0, 0.0], vel: [0.0, 0.0]}
comm: {latency: 0.1, loss: 0.05, stale: 0.5}
noise: true
